// `jl2p generate`: sentences to motion files with a trained model (jl2p/model/text_to_motion.hpp).
#include <filesystem>
#include <vector>

#include "command_registry.hpp"
#include "jl2p/model/text_to_motion.hpp"
#include "jl2p/motion/motion_io.hpp"
#include "jl2p/motion/rigid_bones.hpp"
#include "jl2p/run/defaults.hpp"
#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/data_dir.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"
#include "option_checks.hpp"

namespace jl2p::cli {
namespace {

constexpr std::string_view kNumberPlaceholder = "{n}";

// One output path per sentence: OUT itself for one sentence; with several, OUT must hold
// "{n}", replaced by 1, 2, ...
std::vector<std::filesystem::path> output_paths(const std::string& out, std::size_t count) {
  const std::size_t placeholder = out.find(kNumberPlaceholder);
  if (count == 1 && placeholder == std::string::npos) return {out};
  if (placeholder == std::string::npos) {
    throw InputError(
        "--out",
        "several sentences need a name with {n} in it (e.g. motion_{n}.bvh), got '" + out + "'");
  }
  std::vector<std::filesystem::path> paths;
  for (std::size_t i = 1; i <= count; ++i) {
    std::string path = out;
    path.replace(placeholder, kNumberPlaceholder.size(), std::to_string(i));
    paths.emplace_back(path);
  }
  return paths;
}

}  // namespace

void register_generate_command(CommandRegistry& registry) {
  auto sentences = std::make_shared<std::vector<std::string>>();
  auto model_path = std::make_shared<std::string>(shipped_file(run::kDefaultModelFile).string());
  auto out = std::make_shared<std::string>();
  auto seconds = std::make_shared<std::optional<double>>();  // nothing: the model's own
  auto force = std::make_shared<bool>(false);
  auto plan_path = std::make_shared<std::string>();
  CLI::App& app = registry.add(
      "generate", "Generate motion from sentences with a trained model (BVH, CSV or JSON)", [=] {
        const std::vector<std::filesystem::path> paths = output_paths(*out, sentences->size());
        const Overwrite overwrite = *force ? Overwrite::kReplace : Overwrite::kRefuse;
        for (const auto& path : paths) {
          check_writable_motion_file(path);  // an unknown extension fails before any work
          check_output_file(path, overwrite);
        }
        if (!plan_path->empty()) check_output_file(*plan_path, overwrite);
        const model::TrainedModel model = model::TrainedModel::load(*model_path);
        if (!plan_path->empty() && model.kind != model::ModelKind::kPlan)
          throw InputError("--plan", "only a plan model makes a plan (this is a " +
                                         std::string(model::model_kind_name(model.kind)) +
                                         " model)");
        for (std::size_t i = 0; i < sentences->size() && model.kind != model::ModelKind::kPlan;
             ++i) {
          const auto tokens =
              model::encode_sentence(model, (*sentences)[i], "sentence " + std::to_string(i + 1));
          for (const std::string& word : tokens.unknown_words) {
            log_warn("sentence ", i + 1, ": '", word,
                     "' is not in the model's vocabulary (read as <unk>)");
          }
        }
        model::TextToMotion generator(model);
        // The network's bones stretch from frame to frame; what is written has the motion's
        // median bone lengths (so a BVH reproduces it exactly). All are fitted before any is
        // written.
        const std::vector<model::GeneratedMotion> generated =
            generator.generate(*sentences, *seconds);
        log_duration_plans(generated);
        std::vector<Motion> motions;
        for (const model::GeneratedMotion& raw : generated) {
          const std::string source = "sentence " + std::to_string(motions.size() + 1);
          motions.push_back(fit_rigid_bones(raw.motion, source).motion);
        }
        if (!plan_path->empty()) {
          const std::string json = model::plans_json(generator.understandings(), *sentences);
          write_file_atomically(*plan_path, overwrite, [&](std::ostream& o) { o << json; });
          log_info("wrote ", *plan_path);
        }
        for (std::size_t i = 0; i < motions.size(); ++i) {
          write_motion_file(paths[i], motions[i], overwrite);
          log_info("wrote ", paths[i].string(), " (", motions[i].frame_count(), " frames at ",
                   motions[i].fps(), " fps)");
        }
      });
  app.add_option("SENTENCE", *sentences, "One or more sentences, e.g. \"a person jogs backward\"")
      ->required();
  app.add_option("--model", *model_path, "Model file (jl2p train)")->capture_default_str();
  app.add_option("--out", *out,
                 "Output .bvh, .csv or .json; with several sentences a name with {n}")
      ->required();
  app.add_option("--seconds", *seconds,
                 "Length of each motion (default: the model's predicted duration of each "
                 "command; 4 s for a JL2P model)")
      ->check(number_in(0, model::kMaxMotionSeconds, "seconds", true));
  app.add_option("--plan", *plan_path,
                 "Also write what a plan model understood of each sentence, as JSON");
  app.add_flag("--force", *force, "Replace existing output files");
}

}  // namespace jl2p::cli
