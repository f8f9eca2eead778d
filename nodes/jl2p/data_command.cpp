// `jl2p data ...`: make, import and inspect motion-language corpora (see jl2p/corpus/corpus.hpp).
#include <iostream>

#include "command_registry.hpp"
#include "jl2p/corpus/corpus.hpp"
#include "jl2p/util/error.hpp"
#include "option_checks.hpp"

namespace jl2p::cli {
namespace {

struct CorpusFlags {
  double fps = 12.5;
  double facing_sigma_s = 0.2;
  bool force = false;

  void add_to(CLI::App& app) {
    app.add_option(
           "--fps", fps,
           "Frame rate of the dataset files (12.5 as the paper, 8.333 as the authors' code)")
        ->capture_default_str()
        ->check(number_in(1.0, kMaxFps, "frames per second"));
    app.add_option("--facing-sigma", facing_sigma_s,
                   "Gaussian smoothing of the facing direction, seconds (0 = none)")
        ->capture_default_str()
        ->check(number_in(0.0, 10.0, "s"));
    app.add_flag("--force", force, "Replace an existing corpus in --out");
  }
  CorpusOptions options() const {
    CorpusOptions o;
    o.fps = fps;
    o.facing_sigma_s = facing_sigma_s;
    return o;
  }
  Overwrite overwrite() const { return force ? Overwrite::kReplace : Overwrite::kRefuse; }
};

}  // namespace

void register_data_command(CommandRegistry& registry) {
  CLI::App& group = registry.add_group("data", "Make, import and inspect motion-language corpora");

  {
    auto out = std::make_shared<std::string>();
    auto count = std::make_shared<std::uint64_t>(1000);
    auto seed = std::make_shared<std::uint64_t>(1);
    auto threads = std::make_shared<int>(2);
    auto synth = std::make_shared<SynthOptions>();
    auto flags = std::make_shared<CorpusFlags>();
    CLI::App& app = registry.add(
        "synth",
        "Generate the procedural motion-language corpus (motions, sentences, labels, splits)",
        [=] {
          CorpusOptions options = flags->options();
          options.synth = *synth;
          write_synthetic_corpus(*out, *count, *seed, options, *threads, flags->overwrite());
        },
        &group);
    app.add_option("--out", *out, "Corpus folder to write")->required();
    app.add_option("--count", *count, "Number of samples")
        ->capture_default_str()
        ->check(integer_in(1, 10'000'000));
    app.add_option("--seed", *seed, "Random seed (same seed, same corpus)")
        ->capture_default_str()
        ->check(integer_in(0, kMaxSeed));
    app.add_option("--threads", *threads, "Worker threads")
        ->capture_default_str()
        ->check(integer_in(1, 256));
    app.add_option("--variation", synth->variation,
                   "What no sentence states (idle lengths, which foot leads, a wave's phase and "
                   "rate, ...): varied (drawn at "
                   "random) or canonical (the middle of each range, so one meaning and subject "
                   "make one motion)")
        ->transform(CLI::CheckedTransformer(variation_names()))
        ->capture_default_str();
    app.add_option("--phrasing", synth->phrasing,
                   "How sentences are worded: procedural (the corpus's own templates), kit "
                   "(also the wordings, orders and typing errors of KIT-ML's annotations), "
                   "command (as an operator commands a robot: \"please take three steps back, "
                   "then wave\") or mixed (each sentence in one of these)")
        ->transform(CLI::CheckedTransformer(phrasing_names()))
        ->capture_default_str();
    app.add_option("--meanings", synth->meanings,
                   "What the samples do: classic (one clause, or two in --two-clauses of them) "
                   "or commands (one to three clauses, durations, stepping in place, counts "
                   "from one)")
        ->transform(CLI::CheckedTransformer(meaning_set_names()))
        ->capture_default_str();
    app.add_option("--actions", synth->actions,
                   "Which actions the samples do: all (also pointing, reaching, picking up, "
                   "lifting, wiping, throwing, punching, clapping, stretching, bending, sitting, "
                   "standing up, nodding and looking: about 35% of the clauses) or whole-body "
                   "(walking ... bowing and standing only: the corpora made before those "
                   "actions, their texts, labels and motions the same)")
        ->transform(CLI::CheckedTransformer(action_set_names()))
        ->capture_default_str();
    app.add_flag("--all-combinations", synth->all_combinations,
                 "Train, validate and test on every combination (the shipped model knows "
                 "everything): no test_compositional split of held-out combinations");
    app.add_option("--two-clauses", synth->two_clause_share,
                   "Share of samples whose meaning has two clauses (\"walks forward, then turns "
                   "left\"), with --meanings classic")
        ->capture_default_str()
        ->check(number_in(0, 1, ""));
    flags->add_to(app);
  }
  {
    auto release = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto model = std::make_shared<std::string>();
    auto scale = std::make_shared<std::string>("subject");
    auto splits = std::make_shared<std::string>();
    auto flags = std::make_shared<CorpusFlags>();
    CLI::App& app = registry.add(
        "import-kit", "Import a KIT-ML release folder or zip (NNNNN_mmm.xml + annotations + meta)",
        [=] {
          KitImportOptions kit;
          kit.model = *model;
          kit.scale = *scale == "reference" ? KitScale::kReference : KitScale::kSubjectHeight;
          kit.split_dir = *splits;
          import_kit_release(*release, *out, kit, flags->options(), flags->overwrite());
        },
        &group);
    app.add_option("RELEASE", *release, "KIT-ML release folder or .zip")->required();
    app.add_option("--out", *out, "Corpus folder to write")->required();
    app.add_option("--model", *model, "MMM reference model XML (default: mmm.xml in the release)");
    app.add_option(
           "--scale", *scale,
           "subject: offsets x subject height; reference: the 1 m model, as the JL2P authors")
        ->capture_default_str()
        ->check(CLI::IsMember({"subject", "reference"}));
    app.add_option("--splits", *splits,
                   "Folder with train.txt, val.txt, test.txt (default: seeded 60/20/20)");
    flags->add_to(app);
  }
  {
    auto source = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto source_fps = std::make_shared<double>(12.5);
    auto units = std::make_shared<std::string>("mm");
    auto flags = std::make_shared<CorpusFlags>();
    CLI::App& app = registry.add(
        "import-humanml3d",
        "Import a HumanML3D-style KIT folder (new_joints/*.npy, texts/*.txt, split files)",
        [=] {
          import_humanml3d(*source, *out, *source_fps, *units == "m" ? 1000.0 : 1.0,
                           flags->options(), flags->overwrite());
        },
        &group);
    app.add_option("DIR", *source, "Folder with new_joints/ and texts/")->required();
    app.add_option("--out", *out, "Corpus folder to write")->required();
    app.add_option("--source-fps", *source_fps, "Frame rate of the .npy joints")
        ->capture_default_str()
        ->check(number_in(1.0, kMaxFps, "frames per second"));
    app.add_option("--units", *units, "Units of the .npy joints: mm or m")
        ->capture_default_str()
        ->check(CLI::IsMember({"mm", "m"}));
    flags->add_to(app);
  }
  {
    auto dir = std::make_shared<std::string>();
    CLI::App& app = registry.add(
        "stats", "Print counts, durations, vocabulary size and feature mean/std of a corpus",
        [=] { std::cout << corpus_stats(*dir); }, &group);
    app.add_option("DIR", *dir, "Corpus folder")->required();
  }
}

}  // namespace jl2p::cli
