// Costs of the shared file utilities on the paths every command takes: writing a trajectory
// CSV and reading it back, and checking a model/dataset file on load.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

#include "jl2p/util/binary_file.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/read_file.hpp"

namespace {

// A 60 s trajectory of 20 joints at 100 Hz: the size `jl2p retarget --rate 100` writes.
std::string trajectory_csv_text() {
  std::ostringstream out;
  std::vector<std::string> columns = {"time_s"};
  for (int j = 0; j < 20; ++j) columns.push_back("joint" + std::to_string(j));
  jl2p::CsvWriter writer(out, columns);
  std::vector<double> row(21);
  for (int k = 0; k < 6000; ++k) {
    row[0] = k * 0.01;
    for (int j = 1; j < 21; ++j) row[static_cast<std::size_t>(j)] = 0.001 * k * j - 1.0 / j;
    writer.row(row);
  }
  return out.str();
}

void BM_CsvWrite6000x21(benchmark::State& state) {
  std::vector<double> row(21, 0.123456789);
  for (auto _ : state) {
    std::ostringstream out;
    jl2p::CsvWriter writer(out, std::vector<std::string>(21, "c"));
    for (int k = 0; k < 6000; ++k) writer.row(row);
    benchmark::DoNotOptimize(out.str().size());
  }
  state.SetItemsProcessed(state.iterations() * 6000);
}
BENCHMARK(BM_CsvWrite6000x21)->Unit(benchmark::kMillisecond);

// Baseline for the writer: the same rows with snprintf("%.17g"), also exact but longer text.
void BM_BaselineSnprintfWrite6000x21(benchmark::State& state) {
  char cell[32];
  for (auto _ : state) {
    std::string out;
    for (int k = 0; k < 6000; ++k) {
      for (int j = 0; j < 21; ++j) {
        const int n = std::snprintf(cell, sizeof cell, "%.17g", 0.123456789);
        out.append(cell, static_cast<std::size_t>(n));
        out += j < 20 ? ',' : '\n';
      }
    }
    benchmark::DoNotOptimize(out.size());
  }
  state.SetItemsProcessed(state.iterations() * 6000);
}
BENCHMARK(BM_BaselineSnprintfWrite6000x21)->Unit(benchmark::kMillisecond);

void BM_CsvParse6000x21(benchmark::State& state) {
  const std::string text = trajectory_csv_text();
  for (auto _ : state) {
    auto table = jl2p::parse_numeric_csv(text, "bench");
    benchmark::DoNotOptimize(table.rows.data());
  }
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
}
BENCHMARK(BM_CsvParse6000x21)->Unit(benchmark::kMillisecond);

constexpr std::size_t kTenMegabytesOfFloats = 10 * 1024 * 1024 / sizeof(float);

std::filesystem::path write_ten_megabyte_file() {
  const auto path = std::filesystem::temp_directory_path() / "jl2p_bench_model.bin";
  jl2p::BinaryWriter writer;
  writer.put_array<float>(std::vector<float>(kTenMegabytesOfFloats, 0.5f));
  writer.write_file(path, "JL2PBNCH", 1, jl2p::Overwrite::kReplace);
  return path;
}

// Opening a 10 MB checked binary file (the size limit of a shipped model).
void BM_BinaryOpen10MB(benchmark::State& state) {
  const auto path = write_ten_megabyte_file();
  for (auto _ : state) {
    auto reader = jl2p::BinaryReader::open(path, "JL2PBNCH", 1);
    benchmark::DoNotOptimize(reader.get_array<float>("weights").data());
  }
  std::filesystem::remove(path);
  state.SetBytesProcessed(state.iterations() *
                          static_cast<std::int64_t>(kTenMegabytesOfFloats * 4));
}
BENCHMARK(BM_BinaryOpen10MB)->Unit(benchmark::kMillisecond);

// Baseline: reading the same bytes with no header, size or checksum checks.
void BM_BaselineReadFile10MB(benchmark::State& state) {
  const auto path = write_ten_megabyte_file();
  for (auto _ : state) benchmark::DoNotOptimize(jl2p::read_file(path).data());
  std::filesystem::remove(path);
  state.SetBytesProcessed(state.iterations() *
                          static_cast<std::int64_t>(kTenMegabytesOfFloats * 4));
}
BENCHMARK(BM_BaselineReadFile10MB)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
