// Speed of the JL2P model (and of the sequence model, at the end): one training step of Algorithm 1
// (forward, backward, clipping and Adam; the encoder path alternates like the coin flip does on
// average) and generation. The configurations of bench/RESULTS.md, whose PyTorch baselines on this
// machine (2 threads, OpenBLAS) are 74 samples/s (hidden 1024, batch 100, T 16) and 240 samples/s
// (hidden 256, batch 64, T 32); generation of 50 frames at hidden 256 on one thread: 2.5 ms (target
// < 1 ms). Sentences have 5..15 words (KIT-ML's are ~9 on average), word vectors 300-d.
#include <benchmark/benchmark.h>

#include <random>

#include "jl2p/corpus/synth.hpp"
#include "jl2p/model/command_reader.hpp"
#include "jl2p/model/generate.hpp"
#include "jl2p/model/plan_decoder.hpp"
#include "jl2p/model/sequence_model.hpp"
#include "jl2p/model/text_to_motion.hpp"
#include "jl2p/nn/optimizer.hpp"
#include "jl2p/training/training_step.hpp"

namespace {

using jl2p::model::EncoderPath;
using jl2p::model::Jl2pConfig;
using jl2p::model::Jl2pModel;
using jl2p::model::Sentence;
using jl2p::nn::Index;
using jl2p::nn::Matrix;

constexpr Index kVocabulary = 2000;

Jl2pConfig config_with_hidden(Index hidden) {
  Jl2pConfig config;
  config.vocabulary_size = kVocabulary;
  config.embedding_dim = 300;
  config.hidden_size = hidden;
  return config;
}

Sentence random_sentence(std::mt19937_64& rng, Index min_words, Index max_words) {
  std::uniform_int_distribution<Index> length(min_words, max_words);
  std::uniform_int_distribution<std::int32_t> word(0, kVocabulary - 1);
  Sentence sentence(static_cast<std::size_t>(length(rng)));
  for (auto& w : sentence) w = word(rng);
  return sentence;
}

// Args: hidden, batch, steps (T), threads.
void BM_TrainingStep(benchmark::State& state) {
  const Index hidden = state.range(0), batch_size = state.range(1), steps = state.range(2);
  const int threads = static_cast<int>(state.range(3));
  const Jl2pModel model(config_with_hidden(hidden));
  jl2p::nn::ParameterBuffer<float> params = model.initial_parameters<float>(1);
  jl2p::nn::ParameterBuffer<float> grads(model.layout());
  jl2p::nn::Adam<float> adam(model.layout(), {});
  jl2p::model::ParallelGradients<float> gradients(model, threads);
  std::mt19937_64 rng(2);
  jl2p::model::TrainingBatch<float> batch;
  for (Index b = 0; b < batch_size; ++b) batch.sentences.push_back(random_sentence(rng, 5, 15));
  batch.steps = steps;
  batch.poses = Matrix<float>::Random(68, steps * batch_size);
  int iteration = 0;
  for (auto _ : state) {
    const EncoderPath path = iteration++ % 2 == 0 ? EncoderPath::kSentence : EncoderPath::kPose;
    benchmark::DoNotOptimize(
        gradients.compute(params, batch, path, jl2p::nn::LossKind::kSmoothL1, grads));
    jl2p::nn::clip_gradient_norm(grads, 5.0);
    adam.step(params, grads);
  }
  state.SetItemsProcessed(state.iterations() * batch_size);
  state.counters["params_M"] = static_cast<double>(model.trainable_parameter_count()) / 1e6;
}
BENCHMARK(BM_TrainingStep)
    ->ArgNames({"hidden", "batch", "T", "threads"})
    ->Args({1024, 100, 16, 2})
    ->Args({1024, 100, 16, 1})
    ->Args({256, 64, 32, 2})
    ->Args({256, 64, 32, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// One sentence of 9 words, one thread.
void run_generate(benchmark::State& state, Jl2pConfig config, Index frames, Index window) {
  const Jl2pModel model(config);
  const jl2p::nn::ParameterBuffer<float> params = model.initial_parameters<float>(3);
  std::mt19937_64 rng(4);
  const std::vector<Sentence> sentences = {random_sentence(rng, 9, 9)};
  const Matrix<float> first = Matrix<float>::Zero(68, 1);
  jl2p::model::GenerationWorkspace<float> workspace;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        jl2p::model::generate<float>(model, params, sentences, first, frames, window, workspace));
  }
  state.SetItemsProcessed(state.iterations() * frames);
}

// Args: hidden, frames, window (300-d word vectors).
void BM_Generate(benchmark::State& state) {
  run_generate(state, config_with_hidden(state.range(0)), state.range(1), state.range(2));
}
BENCHMARK(BM_Generate)
    ->ArgNames({"hidden", "frames", "window"})
    ->Args({256, 50, 16})
    ->Args({256, 1, 16})
    ->Args({1024, 50, 16})
    ->Unit(benchmark::kMicrosecond);

// Args: hidden, embedding, frames, window. The shipped model's sizes
// (config/train/jl2p_procedural.yaml): 4 s at 12.5 Hz, target under 1 ms on one core.
void BM_GenerateShippedConfig(benchmark::State& state) {
  Jl2pConfig config = config_with_hidden(state.range(0));
  config.embedding_dim = state.range(1);
  run_generate(state, config, state.range(2), state.range(3));
}
BENCHMARK(BM_GenerateShippedConfig)
    ->ArgNames({"hidden", "embedding", "frames", "window"})
    ->Args({192, 128, 50, 32})
    ->Unit(benchmark::kMicrosecond);

// The sequence model (jl2p/model/sequence_model.hpp) at the shipped sequence config: one
// training step on whole motions of `frames` frames (decoded frames + 1), and the decoding of
// 50 frames from one 9-word sentence on one thread (encoder and duration head included).
jl2p::model::SequenceModel shipped_sequence_model() {
  Jl2pConfig config = config_with_hidden(192);
  config.embedding_dim = 128;
  return jl2p::model::SequenceModel(config);
}

// Args: batch, decoded frames, threads.
void BM_SequenceTrainingStep(benchmark::State& state) {
  const Index batch_size = state.range(0), steps = state.range(1);
  const jl2p::model::SequenceModel model = shipped_sequence_model();
  jl2p::nn::ParameterBuffer<float> params = model.initial_parameters<float>(1);
  jl2p::nn::ParameterBuffer<float> grads(model.layout());
  jl2p::nn::Adam<float> adam(model.layout(), {});
  jl2p::model::ParallelGradients<float> gradients(model, 100.0, static_cast<int>(state.range(2)));
  std::mt19937_64 rng(2);
  jl2p::model::TrainingBatch<float> batch;
  for (Index b = 0; b < batch_size; ++b) batch.sentences.push_back(random_sentence(rng, 5, 15));
  batch.steps = steps;
  batch.poses = Matrix<float>::Random(68, (steps + 1) * batch_size);
  batch.durations_s.assign(static_cast<std::size_t>(batch_size), 4.8);
  for (auto _ : state) {
    benchmark::DoNotOptimize(gradients.compute(params, batch, EncoderPath::kSentence,
                                               jl2p::nn::LossKind::kSmoothL1, grads));
    adam.step(params, grads);
  }
  state.SetItemsProcessed(state.iterations() * batch_size);
}
BENCHMARK(BM_SequenceTrainingStep)
    ->ArgNames({"batch", "frames", "threads"})
    ->Args({100, 60, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_SequenceGenerate(benchmark::State& state) {
  const jl2p::model::SequenceModel model = shipped_sequence_model();
  const jl2p::nn::ParameterBuffer<float> params = model.initial_parameters<float>(3);
  std::mt19937_64 rng(4);
  const std::vector<Sentence> sentences = {random_sentence(rng, 9, 9)};
  const Matrix<float> first = Matrix<float>::Zero(68, 1);
  const std::vector<double> duration = {4.0};
  const Index frames = state.range(0);
  jl2p::model::SequenceModelCache<float> cache;
  jl2p::model::SequenceGenerationWorkspace<float> workspace;
  Matrix<float> outputs;
  for (auto _ : state) {
    model.encode(params, sentences, cache);
    model.generate<float>(params, cache, first, duration, 12.5, frames - 1, workspace, outputs);
    benchmark::DoNotOptimize(outputs.data());
  }
  state.SetItemsProcessed(state.iterations() * frames);
}
BENCHMARK(BM_SequenceGenerate)->ArgNames({"frames"})->Arg(50)->Unit(benchmark::kMicrosecond);

// The plan model (jl2p/model/plan_decoder.hpp, command_parser.hpp) at the shipped plan
// config: one training step of the decoder on whole motions, the decoding of 50 frames of a
// plan, and a sentence read, parsed and planned then decoded (what `jl2p run` does before
// retargeting). Untrained weights: the time does not depend on them.
void BM_PlanTrainingStep(benchmark::State& state) {
  const Index batch_size = state.range(0), steps = state.range(1);
  const jl2p::model::PlanDecoder decoder({.hidden_size = 256, .feature_dim = 68});
  jl2p::nn::ParameterBuffer<float> params = decoder.initial_parameters<float>(1);
  jl2p::nn::ParameterBuffer<float> grads(decoder.layout());
  jl2p::nn::Adam<float> adam(decoder.layout(), {});
  jl2p::model::ParallelGradients<float> gradients(decoder, 1.0, static_cast<int>(state.range(2)));
  jl2p::model::TrainingBatch<float> batch;
  batch.sentences.assign(static_cast<std::size_t>(batch_size), Sentence());
  batch.steps = steps;
  batch.poses = Matrix<float>::Random(68, (steps + 1) * batch_size);
  batch.conditions = Matrix<float>::Random(jl2p::model::kPlanConditions, steps * batch_size);
  for (auto _ : state) {
    benchmark::DoNotOptimize(gradients.compute(params, batch, EncoderPath::kSentence,
                                               jl2p::nn::LossKind::kSmoothL1, grads));
    adam.step(params, grads);
  }
  state.SetItemsProcessed(state.iterations() * batch_size);
}
BENCHMARK(BM_PlanTrainingStep)
    ->ArgNames({"batch", "frames", "threads"})
    ->Args({100, 60, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_PlanGenerate(benchmark::State& state) {
  const jl2p::model::PlanDecoder decoder({.hidden_size = 256, .feature_dim = 68});
  const jl2p::nn::ParameterBuffer<float> params = decoder.initial_parameters<float>(3);
  const Index frames = state.range(0);
  const Matrix<float> conditions = Matrix<float>::Random(jl2p::model::kPlanConditions, frames - 1);
  const Matrix<float> first = Matrix<float>::Zero(68, 1);
  jl2p::model::PlanGenerationWorkspace<float> workspace;
  Matrix<float> outputs;
  for (auto _ : state) {
    decoder.generate<float>(params, first, conditions, frames - 1, workspace, outputs);
    benchmark::DoNotOptimize(outputs.data());
  }
  state.SetItemsProcessed(state.iterations() * frames);
}
BENCHMARK(BM_PlanGenerate)->ArgNames({"frames"})->Arg(50)->Unit(benchmark::kMicrosecond);

// Reading, parsing and planning "walk forward four steps slowly, then wave your right hand
// twice" (12 words), and decoding its plan: the lexicon's WordNet lookups included.
void BM_ParseAndGenerate(benchmark::State& state) {
  const jl2p::text::Lexicon& lexicon = jl2p::text::Lexicon::installed();
  std::vector<std::vector<std::string>> corpus_keys;
  for (const char* sentence :
       {"walk forward four steps slowly", "then wave your right hand twice", "turn left", "jump"}) {
    std::vector<std::string> keys;
    for (const auto& w : lexicon.read(sentence, "bench", 64, [](std::string_view) { return true; }))
      keys.push_back(w.key);
    corpus_keys.push_back(keys);
  }
  const jl2p::text::Vocabulary keys = jl2p::text::Vocabulary::build(corpus_keys);
  const jl2p::model::CommandParser parser({.vocabulary_size = static_cast<Index>(keys.size())});
  const jl2p::nn::ParameterBuffer<float> parser_params = parser.initial_parameters<float>(5);
  const jl2p::model::CommandReader reader(parser, parser_params, keys, lexicon);
  const jl2p::model::PlanDecoder decoder({.hidden_size = 256, .feature_dim = 68});
  const jl2p::nn::ParameterBuffer<float> params = decoder.initial_parameters<float>(3);
  std::mt19937_64 rng(6);
  std::vector<jl2p::Performance> performances;  // tables from the commands corpus's own motions
  for (std::uint64_t i = 0; i < 200; ++i) {
    jl2p::SynthOptions options;
    options.meanings = jl2p::MeaningSet::kCommands;
    performances.push_back(jl2p::performance_of(jl2p::synth_sample(8, i, 12.5, options)));
  }
  const jl2p::model::PlanTables tables = jl2p::model::PlanTables::fit(performances, 12.5);
  const jl2p::Meaning meaning =
      jl2p::parse_description("walk dir=forward speed=slow count=4; wave side=right count=2", "b");
  const Matrix<float> first = Matrix<float>::Zero(68, 1);
  jl2p::model::PlanGenerationWorkspace<float> workspace;
  Matrix<float> outputs;
  Index frames = 0;
  for (auto _ : state) {
    const jl2p::model::ParsedCommand parsed =
        reader.read("walk forward four steps slowly, then wave your right hand twice", "bench");
    benchmark::DoNotOptimize(parsed.confidence);
    // The untrained parser's meaning is noise: plan the meaning the sentence states.
    const jl2p::model::MotionPlan plan = jl2p::model::plan_motion(meaning, tables, "bench");
    frames = jl2p::model::frames_for_seconds(plan.duration_s, 12.5);
    const Matrix<float> conditions = jl2p::model::plan_conditions(plan, 12.5, frames);
    decoder.generate<float>(params, first, conditions.rightCols(frames - 1), frames - 1, workspace,
                            outputs);
    benchmark::DoNotOptimize(outputs.data());
  }
  state.counters["frames"] = static_cast<double>(frames);
}
BENCHMARK(BM_ParseAndGenerate)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
