// Modbus drives as a backend type: `backend: modbus` with a `modbus:` section (transport tcp
// with host and port, or rtu with device, baud, parity, data_bits, stop_bits, rs485; response
// timeout, retries, the enable and disable sequences), each joint with slave, goal, present,
// scale, offset and direction. Format in docs/hardware.md.
#pragma once

#include "jl2p/hw/backend.hpp"
#include "jl2p/hw/hardware_config.hpp"
#include "modbus/modbus_hardware.hpp"

namespace jl2p::hw {

BackendType modbus_backend_type();

// The drive settings a modbus config was read into (std::invalid_argument for another
// backend's config).
const ModbusConfig& modbus_config(const HardwareConfig& config);

}  // namespace jl2p::hw
