#include "jl2p/run/launch.hpp"

#include "jl2p/retarget/retarget.hpp"

#include <cmath>
#include <system_error>

#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"

namespace jl2p::run {
namespace {

std::filesystem::path resolve(const std::filesystem::path& root, const std::string& path) {
  const std::filesystem::path p(path);
  return p.is_absolute() ? p : (root / p).lexically_normal();
}

double number_in(const YamlNode& node, double lower, double upper, const char* range) {
  const auto value = node.as<double>();
  if (!(value > lower && value <= upper) || !std::isfinite(value))
    node.fail(std::string("must be in ") + range);
  return value;
}

}  // namespace

std::filesystem::path package_root_of(const std::filesystem::path& file) {
  std::error_code ec;
  std::filesystem::path dir = std::filesystem::absolute(file, ec).parent_path();
  const std::filesystem::path start = dir;
  for (;;) {
    if (std::filesystem::exists(dir / "package.xml", ec)) return dir;
    if (dir == dir.root_path() || dir.empty()) return start;
    dir = dir.parent_path();
  }
}

void read_node_parameters(const YamlNode& node, const std::filesystem::path& root,
                          NodeParameters& params) {
  RunSettings& session = params.session;
  if (const auto v = node.find("robot")) {
    session.robot = v->as<std::string>();
    if (session.robot.empty()) v->fail("is empty");
    // A mapping file given as a path is relative to the package too; a bare name is a name.
    if (session.robot.find('/') != std::string::npos || session.robot.ends_with(".yaml")) {
      session.robot = resolve(root, session.robot).string();
    }
  }
  if (const auto v = node.find("hardware")) {
    const auto hardware = v->as<std::string>();
    session.hardware = hardware.empty() ? std::string() : resolve(root, hardware).string();
  }
  if (const auto v = node.find("model"))
    session.model = resolve(root, v->as<std::string>()).string();
  if (const auto v = node.find("execute")) params.execute = v->as<bool>();
  if (const auto v = node.find("rate")) params.rate_hz = number_in(*v, 0.0, 1000.0, "(0, 1000] Hz");
  if (const auto v = node.find("seconds"))
    session.seconds = number_in(*v, 0.0, 600.0, "(0, 600] s");
  if (const auto v = node.find("allow_limiting")) session.allow_limiting = v->as<bool>();
  if (const auto v = node.find("play_refused")) session.play_refused = v->as<bool>();
  const auto fit = node.find("fit");
  if (fit) {
    session.fit = fit->as<std::string>();
    parse_fit_mode(session.fit, fit->where());  // time, amplitude, auto or none
  }
  // The old name of `fit`: time_scaling auto (time scaling) or none.
  if (const auto v = node.find("time_scaling")) {
    if (fit) v->fail("is the old name of fit: give one of the two");
    session.fit = fit_mode_name(parse_time_scaling_mode(v->as<std::string>(), v->where()));
    log_warn(v->where(), ": time_scaling is deprecated: use fit: ", session.fit);
  }
}

NodeParameters load_node_parameters(const std::filesystem::path& path) {
  const YamlNode root = YamlNode::load_file(path);
  if (!root.is_map())
    root.fail("a node parameter file must be a map (robot, hardware, model, ...)");
  root.expect_keys({"robot", "hardware", "model", "execute", "rate", "seconds", "fit",
                    "time_scaling", "allow_limiting", "play_refused"});
  NodeParameters params;
  read_node_parameters(root, package_root_of(path), params);
  return params;
}

LaunchFile load_launch_file(const std::filesystem::path& path) {
  const YamlNode root = YamlNode::load_file(path);
  if (!root.is_map()) root.fail("a launch file must be a map (parameters, robot, sentences, ...)");
  root.expect_keys({"parameters", "robot", "hardware", "model", "execute", "rate", "seconds", "fit",
                    "time_scaling", "allow_limiting", "play_refused", "sentences"});
  LaunchFile launch;
  if (const auto file = root.find("parameters")) {
    launch.parameters = load_node_parameters(resolve(path.parent_path(), file->as<std::string>()));
  }
  read_node_parameters(root, package_root_of(path), launch.parameters);
  if (launch.parameters.session.robot.empty())
    root.fail("no robot: set 'robot' here or in its parameters file");
  if (const auto list = root.find("sentences")) {
    launch.sentences.emplace();
    for (const YamlNode& s : list->elements()) launch.sentences->push_back(s.as<std::string>());
    if (launch.sentences->empty())
      list->fail("is empty (leave it out to read sentences from stdin)");
  }
  return launch;
}

}  // namespace jl2p::run
