// The checkpoint file (.jl2pckpt): the trainer's whole state after an epoch or at a stop, in
// the binary format of jl2p/util/binary_file.hpp, so that resume() continues bit-for-bit.
#include <sstream>

#include "jl2p/nn/parameter_io.hpp"
#include "jl2p/util/error.hpp"
#include "trainer_state.hpp"

namespace jl2p::model {
namespace {

constexpr std::string_view kCheckpointMagic = "JL2PCKPT";
constexpr std::uint32_t kCheckpointVersion = 2;  // 2: gradient norms per epoch

void write_history(BinaryWriter& w, const std::vector<EpochReport>& history) {
  w.put<std::uint64_t>(history.size());
  for (const EpochReport& r : history) {
    w.put<std::int32_t>(r.epoch);
    w.put_string(r.phase);
    w.put<std::int64_t>(r.stage_frames);
    w.put<double>(r.train_loss);
    w.put<double>(r.validation_loss);
    w.put<double>(r.gradient_norm_mean);
    w.put<double>(r.gradient_norm_max);
    w.put<double>(r.samples_per_s);
    w.put<double>(r.seconds);
    w.put<double>(r.learning_rate);
    w.put<std::uint8_t>(r.stage_ended ? 1 : 0);
  }
}

}  // namespace

void Trainer::State::write_checkpoint(const std::filesystem::path& path) const {
  BinaryWriter w;
  w.put_string(checkpoint_fingerprint(config));
  w.put_string(corpus_fingerprint);
  w.put<std::int32_t>(epoch);
  w.put<std::uint64_t>(phase);
  w.put<std::uint64_t>(stage);
  w.put<std::int32_t>(stage_epochs);
  w.put<std::int32_t>(rising);
  w.put<double>(previous_validation);
  w.put<double>(best_validation);
  w.put<std::uint8_t>(finished ? 1 : 0);
  w.put_array<std::int32_t>(order);
  w.put<std::uint64_t>(next_sample);
  w.put<double>(epoch_loss);
  w.put<double>(epoch_gradient_norm_sum);
  w.put<double>(epoch_gradient_norm_max);
  w.put<double>(epoch_seconds);
  w.put<double>(total_seconds);
  std::ostringstream engine;
  engine << rng;
  w.put_string(engine.str());
  w.put<std::int64_t>(adam->steps());
  w.put<double>(adam->learning_rate());
  write_history(w, history);
  nn::write_parameters(w, weights);
  nn::write_parameters(w, best_weights);
  if (config.weight_average > 0) nn::write_parameters(w, averaged);  // the config says it is there
  nn::write_parameters(w, adam->first_moment());
  nn::write_parameters(w, adam->second_moment());
  w.write_file(path, kCheckpointMagic, kCheckpointVersion, Overwrite::kReplace);
}

void Trainer::State::read_checkpoint(const std::filesystem::path& path) {
  BinaryReader r = BinaryReader::open(path, kCheckpointMagic, kCheckpointVersion);
  if (r.version() < kCheckpointVersion) {
    // Version 1 lacks the gradient norms; a checkpoint only bridges one run, so start over.
    throw InputError(path.string(), "checkpoint format version " + std::to_string(r.version()) +
                                        " was written by an older jl2p; start the training over "
                                        "(without resuming)");
  }
  if (r.get_string("config") != checkpoint_fingerprint(config)) {
    r.fail("was written with another training config; resume with the same config and flags");
  }
  if (r.get_string("corpus") != corpus_fingerprint) r.fail("was written for another corpus");
  epoch = r.get<std::int32_t>("epoch");
  phase = r.get<std::uint64_t>("phase");
  stage = r.get<std::uint64_t>("stage");
  stage_epochs = r.get<std::int32_t>("stage epochs");
  rising = r.get<std::int32_t>("rising epochs");
  previous_validation = r.get<double>("previous validation loss");
  best_validation = r.get<double>("best validation loss");
  finished = r.get<std::uint8_t>("finished") != 0;
  order = r.get_array<std::int32_t>("sample order");
  next_sample = r.get<std::uint64_t>("next sample");
  // Written between epochs (no order yet), earlier versions kept the last epoch's count here.
  if (order.empty()) next_sample = 0;
  epoch_loss = r.get<double>("epoch loss");
  epoch_gradient_norm_sum = r.get<double>("epoch gradient norm sum");
  epoch_gradient_norm_max = r.get<double>("epoch gradient norm max");
  epoch_seconds = r.get<double>("epoch seconds");
  total_seconds = r.get<double>("total seconds");
  if (phase >= phases.size() || stage >= phases[phase].stages.size() ||
      next_sample > order.size()) {
    r.fail("schedule position is out of range");
  }
  for (std::int32_t i : order) {
    if (i < 0 || static_cast<std::size_t>(i) >= train.samples.size())
      r.fail("sample order is out of range");
  }
  std::istringstream engine(r.get_string("random engine"));
  engine >> rng;
  if (!engine) r.fail("random engine state is damaged");
  const auto steps = r.get<std::int64_t>("optimizer steps");
  const double learning_rate = r.get<double>("learning rate");
  read_history(r);
  nn::read_parameters(r, weights);
  nn::read_parameters(r, best_weights);
  if (config.weight_average > 0) nn::read_parameters(r, averaged);
  ParameterBuffer<float> m(layout()), v(layout());
  nn::read_parameters(r, m);
  nn::read_parameters(r, v);
  r.expect_end();
  if (!(learning_rate > 0) || steps < 0) r.fail("optimizer state is damaged");
  adam->restore(steps, learning_rate, m, v);
}

void Trainer::State::read_history(BinaryReader& r) {
  const auto reports = r.get<std::uint64_t>("history length");
  if (reports != static_cast<std::uint64_t>(epoch))
    r.fail("history does not match the epoch count");
  history.clear();
  for (std::uint64_t k = 0; k < reports; ++k) {
    EpochReport e;
    e.epoch = r.get<std::int32_t>("history epoch");
    e.phase = r.get_string("history phase");
    e.stage_frames = r.get<std::int64_t>("history stage");
    e.train_loss = r.get<double>("history train loss");
    e.validation_loss = r.get<double>("history validation loss");
    e.gradient_norm_mean = r.get<double>("history gradient norm mean");
    e.gradient_norm_max = r.get<double>("history gradient norm max");
    e.samples_per_s = r.get<double>("history samples/s");
    e.seconds = r.get<double>("history seconds");
    e.learning_rate = r.get<double>("history learning rate");
    e.stage_ended = r.get<std::uint8_t>("history stage end") != 0;
    history.push_back(std::move(e));
  }
}

}  // namespace jl2p::model
