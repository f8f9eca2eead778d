// `mpirun -np N jl2p train` as a user runs it, on loopback: N ranks train the weights one process
// with N x threads threads trains, bit for bit; ranks that disagree, or a rank that cannot start,
// end every rank with one error line from rank 0 and nothing written. A build without MPI refuses
// a job of several ranks. Skipped where mpirun is not installed (JL2P_MPIEXEC undefined).
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <thread>

#include "jl2p/model/model_file.hpp"
#include "jl2p/nn/kernels.hpp"
#include "jl2p/testing/cli.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p {
namespace {

using testing::run_jl2p;

constexpr const char* kTinyConfig =
    "hidden_size: 16\nembedding_dim: 8\nbatch_size: 16\nwindow: 8\nmax_epochs: 3\n";
// Long enough (a few seconds) to be stopped part-way.
constexpr const char* kSlowConfig =
    "hidden_size: 48\nembedding_dim: 8\nbatch_size: 16\nwindow: 8\ncurriculum: false\n"
    "patience: 1000\nmax_epochs: 30\n";
constexpr const char* kTinySequenceConfig =
    "model: sequence\nhidden_size: 16\nembedding_dim: 8\nbatch_size: 16\nwindow: 8\n"
    "max_epochs: 2\n";

// mpirun on one machine: more ranks than cores allowed, shared memory and TCP on loopback only
// (no InfiniBand or UCX probing), no single-copy kernel mechanism (containers forbid ptrace).
std::vector<std::string> mpirun(int ranks) {
#ifdef JL2P_MPIEXEC
  return {JL2P_MPIEXEC,
          "--oversubscribe",
          "--bind-to",
          "none",
          "--mca",
          "pml",
          "ob1",
          "--mca",
          "btl",
          "self,vader,tcp",
          "--mca",
          "btl_tcp_if_include",
          "lo",
          "--mca",
          "btl_vader_single_copy_mechanism",
          "none",
          "-np",
          std::to_string(ranks)};
#else
  (void)ranks;
  return {};
#endif
}

// The lines of `err` that are jl2p's (mpirun adds its own notes on a failed job).
std::vector<std::string> jl2p_error_lines(const std::string& err) {
  std::vector<std::string> lines;
  std::size_t begin = 0;
  while (begin < err.size()) {
    std::size_t end = err.find('\n', begin);
    if (end == std::string::npos) end = err.size();
    const std::string line = err.substr(begin, end - begin);
    if (line.starts_with("jl2p: error: ")) lines.push_back(line);
    begin = end + 1;
  }
  return lines;
}

class MpiTrainCli : public ::testing::Test {
 public:
  static void SetUpTestSuite() {
#ifdef JL2P_MPIEXEC
    // CI machines run the tests as root, which mpirun refuses unless told.
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
    setenv("OMPI_MCA_rmaps_base_oversubscribe", "1", 1);
    dir_ = new testing::TempDir();
    std::ofstream(*dir_ / "tiny.yaml") << kTinyConfig;
    std::ofstream(*dir_ / "tiny_sequence.yaml") << kTinySequenceConfig;
    std::ofstream(*dir_ / "slow.yaml") << kSlowConfig;
    for (const auto& [name, count] : {std::pair{"corpus", "80"}, std::pair { "other", "60" }}) {
      const auto synth =
          run_jl2p({"-q", "data", "synth", "--out", (*dir_ / name).string(), "--count", count});
      ASSERT_EQ(synth.exit_code, 0) << synth.err;
    }
    // The corpus with another corpus's normaliser: the same features, scaled otherwise.
    std::filesystem::copy(*dir_ / "corpus", *dir_ / "renormalised");
    std::filesystem::copy_file(*dir_ / "other" / "normaliser.jl2pnorm",
                               *dir_ / "renormalised" / "normaliser.jl2pnorm",
                               std::filesystem::copy_options::overwrite_existing);
#endif
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  void SetUp() override {
#ifndef JL2P_MPIEXEC
    GTEST_SKIP() << "mpirun is not installed (Debian's openmpi-bin)";
#endif
  }
  // For the tests of data-parallel training itself.
  static bool mpi_built_in() {
#ifdef JL2P_MPI_BUILT_IN
    return true;
#else
    return false;
#endif
  }
  static std::filesystem::path path(const std::string& name) {
    return *dir_ / name;
  }

  // `jl2p train` args for one rank (the config, corpus and output under the test folder).
  static std::vector<std::string> train_args(const std::string& config, const std::string& data,
                                             const std::string& out, int threads) {
    return {JL2P_CLI_PATH,
            "-q",
            "train",
            "--data",
            path(data).string(),
            "--config",
            path(config).string(),
            "--out",
            path(out).string(),
            "--threads",
            std::to_string(threads)};
  }
  static testing::ProcessResult train_on_ranks(int ranks, const std::string& config,
                                               const std::string& out, int threads) {
    std::vector<std::string> argv = mpirun(ranks);
    const std::vector<std::string> train = train_args(config, "corpus", out, threads);
    argv.insert(argv.end(), train.begin(), train.end());
    return testing::run_process(argv);
  }
  static testing::ProcessResult train_alone(const std::string& config, const std::string& out,
                                            int threads) {
    return testing::run_process(train_args(config, "corpus", out, threads));
  }
  static std::vector<float> weights_of(const std::string& name) {
    const model::TrainedModel model = model::TrainedModel::load(path(name));
    const auto flat = model.weights.flat();
    return {flat.data(), flat.data() + flat.size()};
  }
  static void expect_same_weights(const std::string& a, const std::string& b) {
    const std::vector<float> x = weights_of(a), y = weights_of(b);
    ASSERT_EQ(x.size(), y.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < x.size(); ++i) differing += x[i] != y[i] ? 1 : 0;
    EXPECT_EQ(differing, 0u) << "of " << x.size() << " weights";
  }

 private:
  static testing::TempDir* dir_;
};
testing::TempDir* MpiTrainCli::dir_ = nullptr;

// `ranks` ranks of `threads` threads against one process of ranks x threads threads.
void expect_ranks_train_like_one_process(const std::string& config, int ranks, int threads,
                                         const std::string& name) {
  const std::string on_ranks = name + "_ranks.jl2pmodel", alone = name + "_alone.jl2pmodel";
  const auto shared = MpiTrainCli::train_on_ranks(ranks, config, on_ranks, threads);
  ASSERT_EQ(shared.exit_code, 0) << shared.err;
  const auto one = MpiTrainCli::train_alone(config, alone, ranks * threads);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  MpiTrainCli::expect_same_weights(on_ranks, alone);
}

TEST_F(MpiTrainCli, TwoRanksTrainTheWeightsOfTwoThreadsBitForBit) {
  if (!mpi_built_in()) GTEST_SKIP() << "this jl2p is built without MPI";
  expect_ranks_train_like_one_process("tiny.yaml", 2, 1, "jl2p_2x1");
  // Only rank 0 wrote: no stray checkpoint, the model says how many ranks made it.
  EXPECT_FALSE(std::filesystem::exists(path("jl2p_2x1_ranks.jl2pmodel.ckpt")));
  EXPECT_NE(
      model::TrainedModel::load(path("jl2p_2x1_ranks.jl2pmodel")).training_json.find("\"ranks\":2"),
      std::string::npos);
}

TEST_F(MpiTrainCli, TwoRanksOfTwoThreadsTrainTheWeightsOfFourThreads) {
  if (!mpi_built_in()) GTEST_SKIP() << "this jl2p is built without MPI";
  expect_ranks_train_like_one_process("tiny.yaml", 2, 2, "jl2p_2x2");
}

TEST_F(MpiTrainCli, TheSequenceModelTrainsAlikeOnTwoRanks) {
  if (!mpi_built_in()) GTEST_SKIP() << "this jl2p is built without MPI";
  expect_ranks_train_like_one_process("tiny_sequence.yaml", 2, 1, "sequence_2x1");
}

// A batch of 2 samples: 3 ranks cannot each take one.
TEST_F(MpiTrainCli, MoreRanksThanTheBatchHasSamplesIsOneErrorAndNothingWritten) {
  if (!mpi_built_in()) GTEST_SKIP() << "this jl2p is built without MPI";
  std::ofstream(path("batch2.yaml")) << "hidden_size: 16\nembedding_dim: 8\nbatch_size: 2\n"
                                        "window: 8\nmax_epochs: 1\n";
  const auto result = train_on_ranks(3, "batch2.yaml", "too_many.jl2pmodel", 1);
  EXPECT_NE(result.exit_code, 0);
  const std::vector<std::string> errors = jl2p_error_lines(result.err);
  ASSERT_EQ(errors.size(), 1u) << result.err;
  EXPECT_NE(errors[0].find("rank 0: jl2p train: 3 ranks for a batch of 2 samples"),
            std::string::npos)
      << errors[0];
  EXPECT_FALSE(std::filesystem::exists(path("too_many.jl2pmodel")));
  EXPECT_FALSE(std::filesystem::exists(path("too_many.jl2pmodel.ckpt")));
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// mpirun's MPMD form gives rank 1 other arguments than rank 0.
testing::ProcessResult train_with_rank1(const std::vector<std::string>& rank0,
                                        const std::vector<std::string>& rank1) {
  std::vector<std::string> argv = mpirun(1);
  argv.insert(argv.end(), rank0.begin(), rank0.end());
  argv.push_back(":");
  argv.insert(argv.end(), {"-np", "1"});
  argv.insert(argv.end(), rank1.begin(), rank1.end());
  return testing::run_process(argv);
}

TEST_F(MpiTrainCli, RanksThatDisagreeAreNamedByRankZeroAndNothingIsWritten) {
  if (!mpi_built_in()) GTEST_SKIP() << "this jl2p is built without MPI";
  struct Case {
    std::vector<std::string> rank1;
    std::string expected;
  };
  std::vector<Case> cases = {
      {train_args("tiny.yaml", "other", "disagree.jl2pmodel", 1),
       "rank 1: its corpus (give every rank the same corpus) differs from rank 0's: rank 0 "
       "'motions "},
      {train_args("tiny.yaml", "corpus", "disagree.jl2pmodel", 2),
       "rank 1: its training config (give every rank the same flags and config file) differs "
       "from rank 0's: rank 0 'threads 1', this rank 'threads 2'"},
      {concat(train_args("tiny.yaml", "corpus", "disagree.jl2pmodel", 1), {"--max-epochs", "1"}),
       "rank 0 'max_epochs 3', this rank 'max_epochs 1'"},
      {train_args("tiny.yaml", "renormalised", "disagree.jl2pmodel", 1), "rank 0 'normaliser "},
      {train_args("tiny.yaml", "no such corpus", "disagree.jl2pmodel", 1),
       "rank 1: " + path("no such corpus").string()},
      // A path too long for the file system: not one of jl2p's errors, still one line.
      {train_args("tiny.yaml", std::string(300, 'x'), "disagree.jl2pmodel", 1),
       "rank 1: internal error: "},
  };
  // A rank on another kernel set (a cluster of mixed CPUs) would sum in another order.
  if (const std::string best = nn::kernels::active().name; best != "generic") {
    cases.push_back(
        {concat({"/usr/bin/env", "JL2P_KERNELS=generic"},
                train_args("tiny.yaml", "corpus", "disagree.jl2pmodel", 1)),
         "rank 1: its kernel set (ranks on different CPUs sum in different orders: set "
         "JL2P_KERNELS to one that every rank's CPU runs) differs from rank 0's: rank 0 '" +
             best + "', this rank 'generic'"});
  }
  for (const Case& c : cases) {
    const auto result =
        train_with_rank1(train_args("tiny.yaml", "corpus", "disagree.jl2pmodel", 1), c.rank1);
    EXPECT_NE(result.exit_code, 0) << c.expected;
    const std::vector<std::string> errors = jl2p_error_lines(result.err);
    ASSERT_EQ(errors.size(), 1u) << result.err;
    EXPECT_NE(errors[0].find(c.expected), std::string::npos) << errors[0];
    EXPECT_FALSE(std::filesystem::exists(path("disagree.jl2pmodel")));
    EXPECT_FALSE(std::filesystem::exists(path("disagree.jl2pmodel.ckpt")));
  }
}

// The ranks of a running `jl2p train --out OUT`, by MPI rank: the processes whose command line
// is this build's jl2p with that output (mpirun's own starts with mpiexec).
std::map<int, pid_t> ranks_writing(const std::filesystem::path& out) {
  std::map<int, pid_t> ranks;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline, environ;
    try {
      cmdline = read_file(entry.path() / "cmdline");
      environ = read_file(entry.path() / "environ");
    } catch (const std::exception&) {
      continue;  // ended meanwhile
    }
    if (!cmdline.starts_with(std::string(JL2P_CLI_PATH) + '\0') ||
        cmdline.find('\0' + out.string() + '\0') == std::string::npos)
      continue;
    const std::string key = std::string("OMPI_COMM_WORLD_RANK=");
    const std::size_t at = environ.find(key);
    if (at == std::string::npos) continue;
    ranks[std::atoi(environ.c_str() + at + key.size())] = std::stoi(name);
  }
  return ranks;
}

// Runs `argv` in the background; once `file` exists, sends `signal` to the listed ranks of the
// job writing `out`. Returns the job's result; fails the test if the file never appeared.
testing::ProcessResult signal_ranks_once(const std::vector<std::string>& argv,
                                         const std::filesystem::path& file,
                                         const std::filesystem::path& out,
                                         const std::vector<int>& ranks, int signal) {
  testing::ProcessResult result;
  std::thread job([&] { result = testing::run_process(argv); });
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!std::filesystem::exists(file) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_TRUE(std::filesystem::exists(file)) << file;
  const std::map<int, pid_t> pids = ranks_writing(out);
  for (int rank : ranks) {
    EXPECT_EQ(pids.count(rank), 1u) << "rank " << rank;
    if (pids.count(rank) == 1) ::kill(pids.at(rank), signal);
  }
  job.join();
  return result;
}

// SIGTERM to one rank (here rank 1, which writes nothing): every rank stops at the same batch,
// rank 0 writes the checkpoint, and --resume ends with the uninterrupted weights.
TEST_F(MpiTrainCli, RanksStoppedPartWayResumeToTheWeightsOfAnUninterruptedRun) {
  if (!mpi_built_in()) GTEST_SKIP() << "this jl2p is built without MPI";
  const auto whole = train_on_ranks(2, "slow.yaml", "whole.jl2pmodel", 1);
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const std::vector<std::string> job =
      concat(mpirun(2), train_args("slow.yaml", "corpus", "stopped.jl2pmodel", 1));
  const auto stopped = signal_ranks_once(job, path("stopped.jl2pmodel.ckpt"),
                                         path("stopped.jl2pmodel"), {1}, SIGTERM);
  ASSERT_FALSE(std::filesystem::exists(path("stopped.jl2pmodel")))
      << "the run ended before the signal: make kSlowConfig longer";
  EXPECT_NE(stopped.exit_code, 0);
  const std::vector<std::string> errors = jl2p_error_lines(stopped.err);
  ASSERT_EQ(errors.size(), 1u) << stopped.err;
  EXPECT_NE(errors[0].find("interrupted: the state is in"), std::string::npos) << errors[0];
  const auto resumed = testing::run_process(concat(job, {"--resume"}));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  expect_same_weights("stopped.jl2pmodel", "whole.jl2pmodel");
}

// A rank killed outright ends the job; the checkpoint rank 0 wrote last is intact and resumes
// on another rank count (here alone, with the same flags).
TEST_F(MpiTrainCli, ARankThatDiesEndsTheJobAndItsCheckpointResumesAlone) {
  if (!mpi_built_in()) GTEST_SKIP() << "this jl2p is built without MPI";
  const std::vector<std::string> rank_args = train_args("slow.yaml", "corpus", "died.jl2pmodel", 1);
  const auto died = signal_ranks_once(concat(mpirun(2), rank_args), path("died.jl2pmodel.ckpt"),
                                      path("died.jl2pmodel"), {1}, SIGKILL);
  EXPECT_NE(died.exit_code, 0);
  ASSERT_FALSE(std::filesystem::exists(path("died.jl2pmodel")))
      << "the run ended before the signal: make kSlowConfig longer";
  ASSERT_TRUE(std::filesystem::exists(path("died.jl2pmodel.ckpt")));
  const auto resumed = testing::run_process(concat(rank_args, {"--resume"}));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(model::TrainedModel::load(path("died.jl2pmodel")).training_json.find("\"epochs\":30"),
            std::string::npos);
}

// Any other command would run once per rank over the same files.
TEST_F(MpiTrainCli, CommandsOtherThanTrainRefuseToRunOnSeveralRanks) {
  const std::vector<std::string> argv = concat(
      mpirun(2),
      {JL2P_CLI_PATH, "-q", "data", "synth", "--out", path("twice").string(), "--count", "5"});
  const auto result = testing::run_process(argv);
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("jl2p data synth: started by mpirun with 2 ranks; only 'jl2p train'"),
            std::string::npos)
      << result.err;
  EXPECT_FALSE(std::filesystem::exists(path("twice")));
}

TEST_F(MpiTrainCli, ABuildWithoutMpiRefusesAJobOfTwoRanks) {
  if (mpi_built_in()) GTEST_SKIP() << "this jl2p is built with MPI";
  const auto result = train_on_ranks(2, "tiny.yaml", "unbuilt.jl2pmodel", 1);
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("built without MPI"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(path("unbuilt.jl2pmodel")));
}

}  // namespace
}  // namespace jl2p
