// The serial bus servos as backend types: `backend: dynamixel` with a `dynamixel:` section and
// `backend: feetech` with a `feetech:` section (device, baud, reply_timeout_s, sync_read, the
// control table; feetech also `series: sts | scs`), each joint with id, counts_per_revolution,
// zero_offset, direction and position_range. Format in docs/hardware.md.
#pragma once

#include "jl2p/hw/backend.hpp"
#include "jl2p/hw/hardware_config.hpp"
#include "servo_bus/servo_bus_hardware.hpp"

namespace jl2p::hw {

BackendType dynamixel_backend_type();
BackendType feetech_backend_type();

// The bus settings a dynamixel or feetech config was read into (std::invalid_argument for
// another backend's config).
const ServoBusConfig& servo_bus_config(const HardwareConfig& config);

}  // namespace jl2p::hw
