// `jl2p render MOTION|"sentence" [--model M] [--robot R] --out view.html [--sheet x.png]`: the
// self-contained HTML viewer of a motion (and of its retargeted robot), and a contact sheet.
// A first argument that is not an existing file is a sentence, generated with --model (default:
// the shipped model).
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "command_registry.hpp"
#include "jl2p/model/text_to_motion.hpp"
#include "jl2p/motion/motion_io.hpp"
#include "jl2p/retarget/retarget.hpp"
#include "jl2p/retarget/robot_catalog.hpp"
#include "jl2p/run/defaults.hpp"
#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/data_dir.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"
#include "jl2p/viz/contact_sheet.hpp"
#include "jl2p/viz/file_names.hpp"
#include "jl2p/viz/viewer.hpp"
#include "motion_input.hpp"
#include "option_checks.hpp"

namespace jl2p::cli {
namespace {

struct RenderArgs {
  std::string input;
  std::string model;              // empty: the shipped model
  std::optional<double> seconds;  // of a generated motion; nothing: the model's own
  std::string robot;
  std::string out;
  std::string sheet;
  int key_frames = 8;
  std::string view = "auto";  // of the contact sheet
  MotionInputArgs motion_input;
  bool force = false;
};

struct RenderInput {
  Motion motion;
  std::string title;   // shown on the page and the sheet
  std::string source;  // names the input in errors
};

RenderInput read_or_generate(const RenderArgs& args) {
  if (std::filesystem::is_regular_file(args.input)) {
    if (!args.model.empty()) {
      log_warn("'", args.input, "' is a file: reading it, --model is not used");
    }
    return {read_motion_file(args.input, motion_read_options(args.motion_input)),
            std::filesystem::path(args.input).filename().string(), args.input};
  }
  const std::string model_path =
      args.model.empty() ? shipped_file(run::kDefaultModelFile).string() : args.model;
  const model::TrainedModel trained = model::TrainedModel::load(model_path);
  model::TextToMotion generator(trained);
  const std::vector<std::string> sentences{args.input};
  log_info("no motion file '", args.input, "': generating it as a sentence with ", model_path);
  std::vector<model::GeneratedMotion> generated = generator.generate(sentences, args.seconds);
  log_duration_plans(generated);
  return {std::move(generated.front().motion), args.input, "sentence"};
}

void run_render(const RenderArgs& args) {
  if (args.out.empty() && args.sheet.empty()) {
    throw InputError("--out", "give --out VIEW.html, --sheet SHEET.png or both");
  }
  if (!args.out.empty()) viz::check_viewer_file_name(args.out);
  if (!args.sheet.empty()) viz::check_picture_file_name(args.sheet);
  // Refuse before any work when an output exists and --force was not given.
  const Overwrite overwrite = args.force ? Overwrite::kReplace : Overwrite::kRefuse;
  for (const auto& path : {args.out, args.sheet}) {
    if (!path.empty()) check_output_file(path, overwrite);
  }
  std::optional<Mapping> mapping;
  if (!args.robot.empty()) mapping = load_mapping(resolve_robot_mapping(args.robot, "--robot"));
  const RenderInput input = read_or_generate(args);

  // All the work before the first file, so that a failure writes neither.
  viz::ViewerScene scene{input.title, input.motion, std::nullopt};
  if (mapping && !args.out.empty()) {
    log_info("retargeting ", input.motion.frame_count(), " frames to ", mapping->ik_model->name());
    const RetargetResult result = retarget_motion(*mapping, input.motion, input.source);
    scene.robot = viz::animate_robot(*mapping, result);
  }
  if (!args.sheet.empty()) {
    viz::ContactSheetOptions sheet;
    sheet.key_frames = args.key_frames;
    sheet.title = input.title;
    sheet.view = viz::parse_sheet_view(args.view, "--view");
    viz::write_contact_sheet(args.sheet, input.motion, input.source, sheet, overwrite);
    std::cout << "wrote " << args.sheet << "\n";
  }
  if (!args.out.empty()) {
    viz::write_viewer_html(args.out, scene, input.source, overwrite);
    std::cout << "wrote " << args.out << "\n";
  }
}

}  // namespace

void register_render_command(CommandRegistry& registry) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App& app = registry.add(
      "render",
      "Animate a motion in a self-contained HTML page (with --robot: the retargeted robot and "
      "its joint plots), and/or draw a contact sheet of key frames",
      [args] { run_render(*args); });
  app.add_option("input", args->input,
                 std::string("Motion file (") + kMotionFormats +
                     "), or a sentence to generate with --model")
      ->required();
  add_motion_input_options(app, args->motion_input);
  app.add_option("--model", args->model,
                 "Trained model file, to render a sentence (default: the shipped model)");
  app.add_option("--seconds", args->seconds,
                 "Length of a generated motion in seconds (default: the model's predicted "
                 "duration; 4 s for a JL2P model)")
      ->check(number_in(0, model::kMaxMotionSeconds, "seconds", true));
  app.add_option("--robot", args->robot,
                 "Also show this robot: name (config/robots/NAME_mapping.yaml) or mapping .yaml");
  app.add_option("--out", args->out, "The viewer page: .html");
  app.add_option("--sheet", args->sheet, "Contact sheet of key frames: .png, .svg or .pdf");
  app.add_option("--key-frames", args->key_frames, "Key frames on the contact sheet (1..64)")
      ->capture_default_str()
      ->check(integer_in(1, 64));
  app.add_option("--view", args->view,
                 "Contact sheet seen from the side, the front (a wave in the frontal plane "
                 "shows) or the top; auto: the side or the front, whichever the motion moves "
                 "across more")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "side", "front", "top"}));
  app.add_flag("--force", args->force, "Replace output files that exist");
}

}  // namespace jl2p::cli
