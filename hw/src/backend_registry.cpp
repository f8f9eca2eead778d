// The backend types a hardware config may name: the built-in ones (hw/backends/) and those a
// program registers. Types are never removed, so a pointer to one stays valid.
#include <deque>
#include <mutex>
#include <stdexcept>

#include "jl2p/hw/backend.hpp"
#include "modbus/modbus_backend.hpp"
#include "servo_bus/servo_bus_backend.hpp"
#include "sim/sim_backend.hpp"

namespace jl2p::hw {
namespace {

struct Registry {
  Registry()
      : types{sim_backend_type(), dynamixel_backend_type(), feetech_backend_type(),
              modbus_backend_type()} {}
  std::mutex mutex;
  std::deque<BackendType> types;  // a deque: growing it keeps the addresses of the others
};

Registry& registry() {
  static Registry instance;
  return instance;
}

}  // namespace

void register_backend_type(BackendType type) {
  if (type.name.empty()) throw std::invalid_argument("a backend type needs a name");
  for (const char* key : {"backend", "executor", "gpio", "joints"}) {
    if (type.name == key) {
      throw std::invalid_argument("backend type name '" + type.name +
                                  "' is a key of the hardware config itself");
    }
  }
  if (!type.parse) throw std::invalid_argument("backend type '" + type.name + "' has no parser");
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  for (const BackendType& known : r.types) {
    if (known.name == type.name) {
      throw std::invalid_argument("backend type '" + type.name + "' is registered already");
    }
  }
  r.types.push_back(std::move(type));
}

const BackendType* find_backend_type(std::string_view name) {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  for (const BackendType& type : r.types) {
    if (type.name == name) return &type;
  }
  return nullptr;
}

std::vector<std::string> backend_type_names() {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  std::vector<std::string> names;
  for (const BackendType& type : r.types) names.push_back(type.name);
  return names;
}

}  // namespace jl2p::hw
