#include "jl2p/nn/parameter_io.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "jl2p/util/csv.hpp"

namespace jl2p::nn {

template <typename Scalar>
void write_parameters(BinaryWriter& writer, const ParameterBuffer<Scalar>& params) {
  const std::vector<ParameterEntry>& entries = params.layout().entries();
  writer.put<std::uint64_t>(entries.size());
  std::vector<float> values;
  for (const ParameterEntry& e : entries) {
    writer.put_string(e.name);
    writer.put<std::uint64_t>(static_cast<std::uint64_t>(e.rows));
    writer.put<std::uint64_t>(static_cast<std::uint64_t>(e.cols));
    values.resize(static_cast<std::size_t>(e.size()));
    for (Index i = 0; i < e.size(); ++i) {
      values[static_cast<std::size_t>(i)] = static_cast<float>(params.data()[e.offset + i]);
    }
    writer.put_array<float>(values);
  }
}

template <typename Scalar>
void read_parameters(BinaryReader& reader, ParameterBuffer<Scalar>& params, double max_magnitude) {
  const std::vector<ParameterEntry>& entries = params.layout().entries();
  const auto count = reader.get<std::uint64_t>("tensor count");
  if (count != entries.size()) {
    reader.fail("holds " + std::to_string(count) + " weight tensors, the model has " +
                std::to_string(entries.size()));
  }
  for (const ParameterEntry& e : entries) {
    const std::string name = reader.get_string("tensor name");
    if (name != e.name) {
      reader.fail("tensor '" + name + "' found where the model expects '" + e.name + "'");
    }
    const auto rows = reader.get<std::uint64_t>(e.name + " rows");
    const auto cols = reader.get<std::uint64_t>(e.name + " cols");
    if (rows != static_cast<std::uint64_t>(e.rows) || cols != static_cast<std::uint64_t>(e.cols)) {
      reader.fail("tensor '" + e.name + "' is " + std::to_string(rows) + " x " +
                  std::to_string(cols) + ", the model expects " + std::to_string(e.rows) + " x " +
                  std::to_string(e.cols));
    }
    const std::vector<float> values = reader.get_array<float>(e.name + " values");
    if (values.size() != static_cast<std::size_t>(e.size())) {
      reader.fail("tensor '" + e.name + "' has " + std::to_string(values.size()) +
                  " values for its " + std::to_string(e.size()) + " entries");
    }
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!std::isfinite(values[i])) {
        reader.fail("tensor '" + e.name + "' holds a non-finite value at index " +
                    std::to_string(i));
      }
      if (std::abs(values[i]) > max_magnitude) {
        std::ostringstream value;
        value << std::setprecision(3) << values[i];
        reader.fail("tensor '" + e.name + "' holds " + value.str() + " at index " +
                    std::to_string(i) + ", beyond any trained weight (at most " +
                    format_number(max_magnitude) + " in magnitude): the file is damaged");
      }
      params.data()[e.offset + static_cast<Index>(i)] = static_cast<Scalar>(values[i]);
    }
  }
}

template void write_parameters<float>(BinaryWriter&, const ParameterBuffer<float>&);
template void write_parameters<double>(BinaryWriter&, const ParameterBuffer<double>&);
template void read_parameters<float>(BinaryReader&, ParameterBuffer<float>&, double);
template void read_parameters<double>(BinaryReader&, ParameterBuffer<double>&, double);

}  // namespace jl2p::nn
