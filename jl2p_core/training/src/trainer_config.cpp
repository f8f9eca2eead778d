#include "jl2p/training/trainer_config.hpp"

#include <cmath>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>

#include "jl2p/util/error.hpp"
#include "jl2p/util/yaml.hpp"

namespace jl2p::model {

const char* loss_name(nn::LossKind loss) {
  return loss == nn::LossKind::kL2 ? "l2" : "smooth_l1";
}
const char* schedule_name(TrainingSchedule s) {
  switch (s) {
    case TrainingSchedule::kJoint: return "joint";
    case TrainingSchedule::kSeparate: return "separate";
    case TrainingSchedule::kLinBaseline: return "lin";
  }
  return "?";
}

std::string checkpoint_fingerprint(const TrainerConfig& c) {
  std::ostringstream out;
  out << c.hidden_size << ' ' << c.embedding_dim << ' ' << c.sentence_layers << ' '
      << c.word_vectors.string() << ' ' << c.freeze_word_vectors << ' ' << c.batch_size << ' '
      << c.learning_rate << ' ' << c.lr_decay << ' ' << c.clip_norm << ' ' << loss_name(c.loss)
      << ' ' << schedule_name(c.schedule) << ' ' << c.window << ' ' << c.curriculum << ' '
      << c.patience << ' ' << c.max_stage_epochs << ' ' << c.max_train_samples << ' ' << c.seed
      << ' ' << c.threads;
  for (Index s : c.stage_lengths()) out << ' ' << s;
  if (c.pad_last_window)
    out << " pad_last_window";  // only when set: older checkpoints stay resumable
  if (c.weight_average > 0) out << " weight_average " << c.weight_average;  // likewise
  if (c.model == ModelKind::kSequence) out << " sequence " << c.duration_weight;
  if (c.model == ModelKind::kPlan) {
    out << " plan " << c.parser_epochs << ' ' << c.parser_lr_decay << ' ' << c.parser_hidden_size
        << ' ' << c.parser_embedding_dim << ' ' << c.parser_slot_size;
    if (c.mirror) out << " mirror";
    if (c.head_loss_weight != 1) out << " head_loss_weight " << c.head_loss_weight;
  }
  return out.str();
}

std::string describe_config(const TrainerConfig& c) {
  std::ostringstream out;
  out << "model " << model_kind_name(c.model) << ", duration_weight " << c.duration_weight
      << ", hidden_size " << c.hidden_size << ", embedding_dim " << c.embedding_dim
      << ", sentence_layers " << c.sentence_layers << ", word_vectors '" << c.word_vectors.string()
      << "', freeze_word_vectors " << c.freeze_word_vectors << ", batch_size " << c.batch_size
      << ", learning_rate " << c.learning_rate << ", lr_decay " << c.lr_decay << ", clip_norm "
      << c.clip_norm << ", weight_average " << c.weight_average << ", loss " << loss_name(c.loss)
      << ", schedule " << schedule_name(c.schedule) << ", window " << c.window
      << ", pad_last_window " << c.pad_last_window << ", curriculum " << c.curriculum << ", stages";
  for (Index stage : c.stage_lengths()) out << ' ' << stage;
  out << ", patience " << c.patience << ", max_stage_epochs " << c.max_stage_epochs
      << ", max_epochs " << c.max_epochs << ", time_budget_s " << c.time_budget_s
      << ", max_train_samples " << c.max_train_samples << ", seed " << c.seed << ", threads "
      << c.threads << ", parser_epochs " << c.parser_epochs << ", parser_lr_decay "
      << c.parser_lr_decay << ", parser_hidden_size " << c.parser_hidden_size
      << ", parser_embedding_dim " << c.parser_embedding_dim << ", parser_slot_size "
      << c.parser_slot_size << ", mirror " << c.mirror;
  if (c.parser_seed) out << ", parser_seed " << *c.parser_seed;
  if (c.head_loss_weight != 1) out << ", head_loss_weight " << c.head_loss_weight;
  return out.str();
}

std::vector<Index> TrainerConfig::stage_lengths() const {
  if (!curriculum) return {window};
  if (!stages.empty()) return stages;
  std::vector<Index> lengths;
  for (Index t = 2; t < window; t *= 2) lengths.push_back(t);
  lengths.push_back(window);
  return lengths;
}

void TrainerConfig::validate(const std::string& where) const {
  const auto need = [&](bool ok, const std::string& what) {
    if (!ok) throw InputError(where, what);
  };
  need(hidden_size >= 1 && hidden_size <= 8192, "hidden_size must be in 1..8192");
  need(embedding_dim >= 1 && embedding_dim <= 4096, "embedding_dim must be in 1..4096");
  need(sentence_layers >= 1 && sentence_layers <= 8, "sentence_layers must be in 1..8");
  need(batch_size >= 1 && batch_size <= 100000, "batch_size must be in 1..100000");
  need(learning_rate > 0 && std::isfinite(learning_rate),
       "learning_rate must be a positive number");
  need(lr_decay > 0 && lr_decay <= 1, "lr_decay must be in (0, 1]");
  need(clip_norm >= 0 && std::isfinite(clip_norm), "clip_norm must be >= 0 (0 = off)");
  need(weight_average >= 0 && weight_average < 1, "weight_average must be in [0, 1) (0 = off)");
  need(window >= 1 && window <= 4096, "window must be in 1..4096 frames");
  need(patience >= 1, "patience must be at least 1 epoch");
  need(max_stage_epochs >= 0, "max_stage_epochs must be >= 0 (0 = no limit)");
  need(max_epochs >= 1, "max_epochs must be at least 1");
  need(time_budget_s >= 0 && std::isfinite(time_budget_s), "time_budget_s must be >= 0 (0 = none)");
  need(max_train_samples >= 0, "max_train_samples must be >= 0 (0 = all)");
  need(threads >= 1 && threads <= 256, "threads must be in 1..256");
  need(parser_epochs >= 1 && parser_epochs <= 1000, "parser_epochs must be in 1..1000");
  need(parser_lr_decay > 0 && parser_lr_decay <= 1, "parser_lr_decay must be in (0, 1]");
  need(head_loss_weight >= 1 && head_loss_weight <= 100, "head_loss_weight must be in [1, 100]");
  need(model == ModelKind::kPlan || head_loss_weight == 1,
       "head_loss_weight is a setting of the plan model");
  need(model == ModelKind::kPlan || !parser_seed, "parser_seed is a setting of the plan model");
  need(parser_hidden_size >= 1 && parser_hidden_size <= 4096,
       "parser_hidden_size must be in 1..4096");
  need(parser_embedding_dim >= 1 && parser_embedding_dim <= 4096,
       "parser_embedding_dim must be in 1..4096");
  need(parser_slot_size >= 1 && parser_slot_size <= 4096, "parser_slot_size must be in 1..4096");
  need(model != ModelKind::kPlan || word_vectors.empty(),
       "word_vectors apply to the jl2p and sequence models (the plan model reads keys)");
  const std::vector<Index> lengths = stage_lengths();
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    need(lengths[i] >= 1 && lengths[i] <= window, "curriculum stages must be in 1..window");
    need(i == 0 || lengths[i] > lengths[i - 1], "curriculum stages must increase");
  }
  need(lengths.back() == window, "the last curriculum stage must be the window length");
  need(duration_weight >= 0 && std::isfinite(duration_weight),
       "duration_weight must be a number >= 0");
  need(model == ModelKind::kJl2p || schedule == TrainingSchedule::kJoint,
       "schedule applies to the jl2p model only (the sequence model has one path)");
  need(model == ModelKind::kJl2p || !pad_last_window,
       "pad_last_window applies to the jl2p model only (the sequence model trains whole motions)");
  need(model == ModelKind::kPlan || !mirror, "mirror applies to the plan model only");
}

namespace {

// `value` set to the choice `key` names, one of `choices` (in the order the error lists them);
// unchanged when the key is absent.
template <typename T>
void read_choice(const YamlNode& root, std::string_view key,
                 const std::vector<std::pair<std::string, T>>& choices, T& value) {
  const auto node = root.find(key);
  if (!node) return;
  const auto name = node->as<std::string>();
  std::string expected;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (choices[i].first == name) {
      value = choices[i].second;
      return;
    }
    expected += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i].first;
  }
  node->fail("expected " + expected + ", got '" + name + "'");
}

void read_network(const YamlNode& root, const std::filesystem::path& path, TrainerConfig& c) {
  if (const auto model = root.find("model")) {
    const auto name = model->as<std::string>();
    const std::optional<ModelKind> kind = parse_model_kind(name);
    if (!kind) model->fail("expected jl2p, sequence or plan, got '" + name + "'");
    c.model = *kind;
  }
  c.duration_weight = root.get_or<double>("duration_weight", c.duration_weight);
  c.hidden_size = root.get_or<std::int64_t>("hidden_size", c.hidden_size);
  c.embedding_dim = root.get_or<std::int64_t>("embedding_dim", c.embedding_dim);
  c.sentence_layers = root.get_or<int>("sentence_layers", c.sentence_layers);
  if (const auto vectors = root.find("word_vectors")) {
    c.word_vectors = vectors->as<std::string>();
    if (c.word_vectors.is_relative()) c.word_vectors = path.parent_path() / c.word_vectors;
  }
  c.freeze_word_vectors = root.get_or<bool>("freeze_word_vectors", c.freeze_word_vectors);
  c.parser_epochs = root.get_or<int>("parser_epochs", c.parser_epochs);
  c.parser_lr_decay = root.get_or<double>("parser_lr_decay", c.parser_lr_decay);
  c.parser_hidden_size = root.get_or<std::int64_t>("parser_hidden_size", c.parser_hidden_size);
  c.parser_embedding_dim =
      root.get_or<std::int64_t>("parser_embedding_dim", c.parser_embedding_dim);
  c.parser_slot_size = root.get_or<std::int64_t>("parser_slot_size", c.parser_slot_size);
  if (root.find("parser_seed")) c.parser_seed = root.get_or<std::uint64_t>("parser_seed", 0);
  c.head_loss_weight = root.get_or<double>("head_loss_weight", c.head_loss_weight);
  c.mirror = root.get_or<bool>("mirror", c.mirror);
}

void read_optimisation(const YamlNode& root, TrainerConfig& c) {
  c.batch_size = root.get_or<std::int64_t>("batch_size", c.batch_size);
  c.learning_rate = root.get_or<double>("learning_rate", c.learning_rate);
  c.lr_decay = root.get_or<double>("lr_decay", c.lr_decay);
  c.clip_norm = root.get_or<double>("clip_norm", c.clip_norm);
  c.weight_average = root.get_or<double>("weight_average", c.weight_average);
  read_choice<nn::LossKind>(
      root, "loss", {{"smooth_l1", nn::LossKind::kSmoothL1}, {"l2", nn::LossKind::kL2}}, c.loss);
  read_choice<TrainingSchedule>(root, "schedule",
                                {{"joint", TrainingSchedule::kJoint},
                                 {"separate", TrainingSchedule::kSeparate},
                                 {"lin", TrainingSchedule::kLinBaseline}},
                                c.schedule);
  c.seed = root.get_or<std::uint64_t>("seed", c.seed);
  c.threads = root.get_or<int>("threads", c.threads);
}

void read_curriculum(const YamlNode& root, TrainerConfig& c) {
  c.window = root.get_or<std::int64_t>("window", c.window);
  c.pad_last_window = root.get_or<bool>("pad_last_window", c.pad_last_window);
  c.curriculum = root.get_or<bool>("curriculum", c.curriculum);
  if (const auto stages = root.find("stages")) {
    for (const YamlNode& s : stages->elements()) c.stages.push_back(s.as<std::int64_t>());
  }
  c.patience = root.get_or<int>("patience", c.patience);
  c.max_stage_epochs = root.get_or<int>("max_stage_epochs", c.max_stage_epochs);
  c.max_epochs = root.get_or<int>("max_epochs", c.max_epochs);
  c.time_budget_s = root.get_or<double>("time_budget_s", c.time_budget_s);
  c.max_train_samples = root.get_or<std::int64_t>("max_train_samples", c.max_train_samples);
}

}  // namespace

TrainerConfig TrainerConfig::load_yaml(const std::filesystem::path& path) {
  const YamlNode root = YamlNode::load_file(path);
  if (!root.is_map()) root.fail("expected a map of training settings");
  root.expect_keys({"model",
                    "duration_weight",
                    "hidden_size",
                    "embedding_dim",
                    "sentence_layers",
                    "word_vectors",
                    "freeze_word_vectors",
                    "batch_size",
                    "learning_rate",
                    "lr_decay",
                    "clip_norm",
                    "weight_average",
                    "loss",
                    "schedule",
                    "window",
                    "pad_last_window",
                    "curriculum",
                    "stages",
                    "patience",
                    "max_stage_epochs",
                    "max_epochs",
                    "time_budget_s",
                    "max_train_samples",
                    "seed",
                    "threads",
                    "parser_epochs",
                    "parser_lr_decay",
                    "parser_hidden_size",
                    "parser_embedding_dim",
                    "parser_slot_size",
                    "parser_seed",
                    "head_loss_weight",
                    "mirror"});
  TrainerConfig c;
  read_network(root, path, c);
  read_optimisation(root, c);
  read_curriculum(root, c);
  c.validate(path.string());
  return c;
}

}  // namespace jl2p::model
