#include "jl2p/motion/bvh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "jl2p/motion/mmm.hpp"
#include "jl2p/motion/rigid_bones.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/text.hpp"

namespace jl2p {

const std::array<int, kit::kJointCount> kBvhParents = {-1, 0,  1,  2,  3,  2, 5,  6,  2,  8, 9,
                                                       0,  11, 12, 13, 14, 0, 16, 17, 18, 19};

namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

constexpr double kDegrees = 180.0 / std::numbers::pi;
constexpr double kTiny = 1e-9;  // mm; below this a bone has no direction

enum class Channel { kXposition, kYposition, kZposition, kXrotation, kYrotation, kZrotation };
constexpr std::array<std::string_view, 6> kChannelNames = {"Xposition", "Yposition", "Zposition",
                                                           "Xrotation", "Yrotation", "Zrotation"};

struct BvhJoint {
  std::string name;
  int parent = -1;
  Vec3 offset = Vec3::Zero();  // file units, in the parent's frame
  std::vector<Channel> channels;
  std::optional<Vec3> end_site;
};

// The hierarchy of a BVH file; joints in file order, parents before children.
struct BvhSkeleton {
  std::vector<BvhJoint> joints;
  int channel_count = 0;
};

Mat3 axis_rotation(Channel channel, double degrees) {
  const double radians = degrees / kDegrees;
  switch (channel) {
    case Channel::kXrotation: return Eigen::AngleAxisd(radians, Vec3::UnitX()).toRotationMatrix();
    case Channel::kYrotation: return Eigen::AngleAxisd(radians, Vec3::UnitY()).toRotationMatrix();
    default: return Eigen::AngleAxisd(radians, Vec3::UnitZ()).toRotationMatrix();
  }
}

// Global positions (file units) of every joint for one frame of channel values.
void forward_kinematics(const BvhSkeleton& skeleton, const double* values,
                        std::vector<Vec3>& positions, std::vector<Mat3>& rotations) {
  positions.resize(skeleton.joints.size());
  rotations.resize(skeleton.joints.size());
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const BvhJoint& joint = skeleton.joints[j];
    Vec3 translation = joint.offset;
    Mat3 local = Mat3::Identity();
    for (const Channel channel : joint.channels) {
      const double value = *values++;
      switch (channel) {
        case Channel::kXposition: translation.x() = value; break;
        case Channel::kYposition: translation.y() = value; break;
        case Channel::kZposition: translation.z() = value; break;
        default: local = local * axis_rotation(channel, value); break;
      }
    }
    if (joint.parent < 0) {
      positions[j] = translation;
      rotations[j] = local;
    } else {
      const auto parent = static_cast<std::size_t>(joint.parent);
      positions[j] = positions[parent] + rotations[parent] * translation;
      rotations[j] = rotations[parent] * local;
    }
  }
}

// ---- export ----

// The smallest rotation turning direction `from` onto direction `to`. Eigen's
// Quaternion::FromTwoVectors loses about half the digits when the two are nearly opposite (a
// knee bent back on itself: 1 + cos near 1e-12 moves the child by some 0.01 mm); the angle from
// atan2(|from x to|, from . to) about the cross product keeps them.
Mat3 rotation_between(const Vec3& from, const Vec3& to) {
  const Vec3 axis = from.cross(to);
  const double sine = axis.norm();  // |from| |to| sin(angle)
  const double cosine = from.dot(to);
  if (sine <= 1e-15 * from.norm() * to.norm()) {
    // Parallel: no turn; opposite: half a turn about any perpendicular axis.
    return cosine >= 0 ? Mat3::Identity()
                       : Mat3(Eigen::AngleAxisd(std::numbers::pi, from.unitOrthogonal()));
  }
  return Mat3(Eigen::AngleAxisd(std::atan2(sine, cosine), axis / sine));
}

// ZXY Euler angles (radians) of `m` = Rz(a) Rx(b) Ry(c), the one of the two equivalent
// solutions (and 2 pi multiples) nearest to `previous`, so curves stay continuous.
Vec3 euler_zxy_near(const Mat3& m, const Vec3& previous) {
  const double sin_b = std::clamp(m(2, 1), -1.0, 1.0);
  const double b = std::asin(sin_b);
  double a = 0;
  double c = 0;
  if (std::sqrt(m(0, 1) * m(0, 1) + m(1, 1) * m(1, 1)) > 1e-9) {
    a = std::atan2(-m(0, 1), m(1, 1));
    c = std::atan2(-m(2, 0), m(2, 2));
  } else {  // gimbal lock (b = +-90 deg): only a + c (or c - a) is defined; keep a
    a = previous.x();
    c = sin_b > 0 ? std::atan2(m(0, 2), m(0, 0)) - a : std::atan2(m(0, 2), m(0, 0)) + a;
  }
  const auto unwrap = [](double angle, double near) {
    return angle + 2 * std::numbers::pi * std::round((near - angle) / (2 * std::numbers::pi));
  };
  const auto nearest = [&](const Vec3& angles) {
    return Vec3(unwrap(angles.x(), previous.x()), unwrap(angles.y(), previous.y()),
                unwrap(angles.z(), previous.z()));
  };
  const Vec3 first = nearest(Vec3(a, b, c));
  const Vec3 second =
      nearest(Vec3(a + std::numbers::pi, std::numbers::pi - b, c + std::numbers::pi));
  return (first - previous).cwiseAbs().sum() <= (second - previous).cwiseAbs().sum() ? first
                                                                                     : second;
}

using Children = std::array<std::vector<int>, kit::kJointCount>;

Children bvh_children() {
  Children children;
  for (int j = 1; j < kit::kJointCount; ++j)
    children[static_cast<std::size_t>(kBvhParents[static_cast<std::size_t>(j)])].push_back(j);
  return children;
}

void write_joint(std::ostream& out, const BvhSkeleton& skeleton, const Children& children, int j,
                 int depth) {
  const std::string indent(static_cast<std::size_t>(2 * depth), ' ');
  const BvhJoint& joint = skeleton.joints[static_cast<std::size_t>(j)];
  out << indent << (j == 0 ? "ROOT " : "JOINT ") << joint.name << "\n" << indent << "{\n";
  out << indent << "  OFFSET " << format_number(joint.offset.x()) << " "
      << format_number(joint.offset.y()) << " " << format_number(joint.offset.z()) << "\n";
  out << indent << "  CHANNELS " << joint.channels.size();
  for (const Channel channel : joint.channels)
    out << " " << kChannelNames[static_cast<std::size_t>(channel)];
  out << "\n";
  for (const int child : children[static_cast<std::size_t>(j)])
    write_joint(out, skeleton, children, child, depth + 1);
  if (joint.end_site) {
    out << indent << "  End Site\n"
        << indent << "  {\n"
        << indent << "    OFFSET " << format_number(joint.end_site->x()) << " "
        << format_number(joint.end_site->y()) << " " << format_number(joint.end_site->z()) << "\n"
        << indent << "  }\n";
  }
  out << indent << "}\n";
}

// The exported hierarchy (KIT joints, root translation and ZXY rotation channels) with the rest
// bone vectors its offsets are made from.
struct ExportSkeleton {
  BvhSkeleton skeleton;
  std::array<Vec3, kit::kJointCount> rest;  // mm, each joint's offset from its parent
};

// Rest offsets (file units): the mean length of each bone along its frame-0 direction; each
// leaf gets an End Site.
ExportSkeleton export_skeleton(const Motion& motion, const Children& children) {
  const int frames = motion.frame_count();
  const double mm_to_unit = 1.0 / kBvhMillimetresPerUnit;
  ExportSkeleton result;
  BvhSkeleton& skeleton = result.skeleton;
  std::array<Vec3, kit::kJointCount>& rest = result.rest;
  skeleton.joints.resize(kit::kJointCount);
  rest.fill(Vec3::Zero());
  for (int j = 0; j < kit::kJointCount; ++j) {
    BvhJoint& joint = skeleton.joints[static_cast<std::size_t>(j)];
    joint.name = std::string(kit::kJointNames[static_cast<std::size_t>(j)]);
    joint.parent = kBvhParents[static_cast<std::size_t>(j)];
    if (j == 0) {
      joint.channels = {Channel::kXposition, Channel::kYposition, Channel::kZposition,
                        Channel::kZrotation, Channel::kXrotation, Channel::kYrotation};
      continue;
    }
    joint.channels = {Channel::kZrotation, Channel::kXrotation, Channel::kYrotation};
    double mean_length = 0;
    for (int f = 0; f < frames; ++f)
      mean_length += (motion.joint(f, j) - motion.joint(f, joint.parent)).norm();
    mean_length /= frames;
    const Vec3 first = motion.joint(0, j) - motion.joint(0, joint.parent);
    rest[static_cast<std::size_t>(j)] =
        first.norm() > kTiny ? Vec3(first.normalized() * mean_length) : Vec3::Zero();
    joint.offset = rest[static_cast<std::size_t>(j)] * mm_to_unit;
  }
  for (int j = 0; j < kit::kJointCount; ++j) {
    if (children[static_cast<std::size_t>(j)].empty()) {
      // A tip so that the leaf's bone has a length in animation tools: half its incoming bone.
      skeleton.joints[static_cast<std::size_t>(j)].end_site =
          0.5 * skeleton.joints[static_cast<std::size_t>(j)].offset;
    }
  }
  skeleton.channel_count = 6 + 3 * (kit::kJointCount - 1);
  return result;
}

// The global rotation of joint `j` in frame `f` that maps its rest child offsets onto the
// frame's bone vectors (the parent's rotation for a leaf or a bone with no direction).
Mat3 joint_global_rotation(const Motion& motion, int f, int j, const std::vector<int>& kids,
                           const std::array<Vec3, kit::kJointCount>& rest,
                           const Mat3& parent_global) {
  Mat3 rotation = parent_global;
  if (kids.size() == 1) {
    const int child = kids.front();
    const Vec3 from = parent_global * rest[static_cast<std::size_t>(child)];
    const Vec3 to = motion.joint(f, child) - motion.joint(f, j);
    if (from.norm() > kTiny && to.norm() > kTiny) {
      rotation = rotation_between(from, to) * parent_global;
    }
  } else if (kids.size() > 1) {
    std::vector<Vec3> from;
    std::vector<Vec3> to;
    for (const int child : kids) {
      from.push_back(rest[static_cast<std::size_t>(child)]);
      to.push_back(motion.joint(f, child) - motion.joint(f, j));
    }
    rotation = best_fit_rotation(from, to);
  }
  return rotation;
}

// Channel values of every frame, frame after frame: root position (file units), then per joint
// local = parent^T * global as continuous ZXY Euler angles (degrees).
std::vector<double> export_channel_values(const Motion& motion, const ExportSkeleton& exported,
                                          const Children& children) {
  const int frames = motion.frame_count();
  const double mm_to_unit = 1.0 / kBvhMillimetresPerUnit;
  const BvhSkeleton& skeleton = exported.skeleton;
  std::vector<double> values(static_cast<std::size_t>(frames) *
                             static_cast<std::size_t>(skeleton.channel_count));
  std::array<Vec3, kit::kJointCount> previous_angles;  // Eigen does not zero on {}
  previous_angles.fill(Vec3::Zero());
  std::array<Mat3, kit::kJointCount> global{};
  for (int f = 0; f < frames; ++f) {
    double* row = values.data() +
                  static_cast<std::size_t>(f) * static_cast<std::size_t>(skeleton.channel_count);
    for (int j = 0; j < kit::kJointCount; ++j) {
      const int parent = kBvhParents[static_cast<std::size_t>(j)];
      const Mat3 parent_global =
          parent < 0 ? Mat3::Identity() : global[static_cast<std::size_t>(parent)];
      const Mat3 rotation = joint_global_rotation(
          motion, f, j, children[static_cast<std::size_t>(j)], exported.rest, parent_global);
      global[static_cast<std::size_t>(j)] = rotation;
      const Mat3 local = parent_global.transpose() * rotation;
      const Vec3 angles = euler_zxy_near(local, previous_angles[static_cast<std::size_t>(j)]);
      previous_angles[static_cast<std::size_t>(j)] = angles;
      if (j == 0) {
        for (int a = 0; a < 3; ++a) *row++ = motion.joint(f, 0)[a] * mm_to_unit;
      }
      *row++ = angles.x() * kDegrees;  // Z
      *row++ = angles.y() * kDegrees;  // X
      *row++ = angles.z() * kDegrees;  // Y
    }
  }
  return values;
}

// Writes the MOTION section, one line of channel values per frame, and measures how far the
// file's forward kinematics lands from the motion (mm).
BvhExportStats write_frames(std::ostream& out, const BvhSkeleton& skeleton, const Motion& motion,
                            const std::vector<double>& values) {
  const int frames = motion.frame_count();
  out << "MOTION\nFrames: " << frames << "\nFrame Time: " << format_number(1.0 / motion.fps())
      << "\n";
  BvhExportStats stats;
  std::vector<Vec3> positions;
  std::vector<Mat3> rotations;
  std::string line;
  for (int f = 0; f < frames; ++f) {
    const double* row = values.data() + static_cast<std::size_t>(f) *
                                            static_cast<std::size_t>(skeleton.channel_count);
    line.clear();
    for (int c = 0; c < skeleton.channel_count; ++c) {
      if (c) line += ' ';
      line += format_number(row[c]);
    }
    out << line << "\n";
    forward_kinematics(skeleton, row, positions, rotations);
    for (int j = 0; j < kit::kJointCount; ++j) {
      const double error =
          (positions[static_cast<std::size_t>(j)] * kBvhMillimetresPerUnit - motion.joint(f, j))
              .norm();
      stats.max_error_mm = std::max(stats.max_error_mm, error);
    }
  }
  return stats;
}

}  // namespace

BvhExportStats write_motion_bvh(std::ostream& out, const Motion& motion) {
  const Children children = bvh_children();
  const ExportSkeleton exported = export_skeleton(motion, children);
  const std::vector<double> values = export_channel_values(motion, exported, children);
  out << "HIERARCHY\n";
  write_joint(out, exported.skeleton, children, 0, 0);
  return write_frames(out, exported.skeleton, motion, values);
}

// ---- import ----

namespace {

struct Token {
  std::string_view text;
  int line = 0;
};

class BvhParser {
 public:
  BvhParser(std::string_view text, std::string source) : source_(std::move(source)) {
    int line = 1;
    std::size_t i = 0;
    while (i < text.size()) {
      const char c = text[i];
      if (c == '\n') {
        ++line;
        ++i;
      } else if (c == ' ' || c == '\t' || c == '\r') {
        ++i;
      } else {
        const std::size_t start = i;
        while (i < text.size() && text[i] != ' ' && text[i] != '\t' && text[i] != '\r' &&
               text[i] != '\n')
          ++i;
        tokens_.push_back({text.substr(start, i - start), line});
      }
    }
  }

  [[noreturn]] void fail(const std::string& message) const {
    const int line = position_ < tokens_.size() ? tokens_[position_].line
                     : tokens_.empty()          ? 1
                                                : tokens_.back().line;
    throw InputError(source_ + ":" + std::to_string(line), message);
  }

  bool at_end() const { return position_ >= tokens_.size(); }
  const Token& peek() const {
    if (at_end()) fail("unexpected end of file");
    return tokens_[position_];
  }
  std::string_view next() {
    const Token& token = peek();
    ++position_;
    return token.text;
  }
  void expect(std::string_view word) {
    if (at_end()) fail("unexpected end of file, expected '" + std::string(word) + "'");
    if (peek().text != word)
      fail("expected '" + std::string(word) + "', got '" + std::string(peek().text) + "'");
    ++position_;
  }
  // A bone length or offset: within 10^6 of the file's units (a km in mm, 10 km in cm).
  double bone_number(const char* what) {
    const std::string_view text = at_end() ? std::string_view() : peek().text;
    const double value = number(what);
    if (std::abs(value) > 1e6) {
      --position_;
      fail(std::string(what) + ": '" + std::string(text) +
           "' is beyond 10^6 (no body is that big)");
    }
    return value;
  }

  double number(const char* what) {
    if (at_end()) fail(std::string("unexpected end of file, expected ") + what);
    const std::string_view text = peek().text;
    double value = 0;
    const char* first = text.data();
    if (*first == '+') ++first;
    const auto result = std::from_chars(first, text.data() + text.size(), value);
    if (result.ec != std::errc() || result.ptr != text.data() + text.size() ||
        !std::isfinite(value)) {
      fail(std::string(what) + ": '" + std::string(text) + "' is not a finite number");
    }
    ++position_;
    return value;
  }
  int line() const { return at_end() ? -1 : tokens_[position_].line; }

  BvhSkeleton hierarchy() {
    expect("HIERARCHY");
    expect("ROOT");
    BvhSkeleton skeleton;
    // Iterative descent (no recursion, so deep or hostile files cannot exhaust the stack).
    std::vector<int> open;  // joints whose '}' is pending; -2 marks an End Site
    start_joint(skeleton, -1);
    open.push_back(0);
    while (!open.empty()) {
      const std::string_view word = next();
      const int current = open.back();
      if (word == "}") {
        open.pop_back();
      } else if (current == -2) {
        fail("unexpected '" + std::string(word) + "' in an End Site (expected OFFSET or '}')");
      } else if (word == "OFFSET") {
        Vec3& offset = skeleton.joints[static_cast<std::size_t>(current)].offset;
        for (int a = 0; a < 3; ++a) offset[a] = bone_number("OFFSET");
      } else if (word == "CHANNELS") {
        channels(skeleton, skeleton.joints[static_cast<std::size_t>(current)]);
      } else if (word == "JOINT") {
        open.push_back(start_joint(skeleton, current));
      } else if (word == "End") {
        expect("Site");
        expect("{");
        expect("OFFSET");
        Vec3 end;
        for (int a = 0; a < 3; ++a) end[a] = bone_number("End Site OFFSET");
        skeleton.joints[static_cast<std::size_t>(current)].end_site = end;
        open.push_back(-2);
      } else {
        --position_;
        fail("unexpected '" + std::string(word) + "' in joint '" +
             skeleton.joints[static_cast<std::size_t>(current)].name + "'");
      }
    }
    return skeleton;
  }

  // The MOTION section: channel values per frame, each frame on one line.
  std::vector<double> motion(const BvhSkeleton& skeleton, int& frames, double& frame_time) {
    expect("MOTION");
    expect("Frames:");
    const double frame_count = number("Frames");
    if (frame_count < 1 || frame_count != std::floor(frame_count))
      fail("Frames must be a positive whole number");
    expect("Frame");
    expect("Time:");
    frame_time = number("Frame Time");
    if (!(frame_time >= 1.0 / Motion::kMaxFps && frame_time <= 1.0 / Motion::kMinFps)) {
      static_assert(Motion::kMinFps == 1.0 && Motion::kMaxFps == 2000.0, "the text below");
      fail("Frame Time must be 0.0005 to 1 s (1 to 2000 frames per second)");
    }
    const std::size_t per_frame = static_cast<std::size_t>(skeleton.channel_count);
    const std::size_t remaining = tokens_.size() - position_;
    if (per_frame == 0) fail("the hierarchy has no channels");
    if (frame_count * static_cast<double>(per_frame) != static_cast<double>(remaining)) {
      fail("Frames: " + format_number(frame_count) + " needs " +
           format_number(frame_count * static_cast<double>(per_frame)) +
           " channel values, the file has " + std::to_string(remaining));
    }
    frames = static_cast<int>(frame_count);
    std::vector<double> values(remaining);
    for (std::size_t f = 0; f < static_cast<std::size_t>(frames); ++f) {
      const int line_of_frame = line();
      for (std::size_t c = 0; c < per_frame; ++c) {
        if (line() != line_of_frame)
          fail("frame " + std::to_string(f) + " has " + std::to_string(c) + " values, expected " +
               std::to_string(per_frame));
        values[f * per_frame + c] = number("channel value");
      }
    }
    return values;
  }

 private:
  int start_joint(BvhSkeleton& skeleton, int parent) {
    const std::string name(next());
    if (!joint_names_.insert(name).second) {  // a set: linear in the joint count, not quadratic
      --position_;
      fail("joint '" + name + "' defined twice");
    }
    expect("{");
    BvhJoint joint;
    joint.name = name;
    joint.parent = parent;
    skeleton.joints.push_back(std::move(joint));
    return static_cast<int>(skeleton.joints.size()) - 1;
  }

  void channels(BvhSkeleton& skeleton, BvhJoint& joint) {
    if (!joint.channels.empty()) fail("joint '" + joint.name + "' has two CHANNELS lines");
    const double count = number("CHANNELS count");
    if (count < 0 || count > 6 || count != std::floor(count)) fail("CHANNELS count must be 0 to 6");
    for (int i = 0; i < static_cast<int>(count); ++i) {
      const std::string_view name = next();
      bool known = false;
      for (std::size_t c = 0; c < kChannelNames.size(); ++c) {
        if (kChannelNames[c] == name) {
          joint.channels.push_back(static_cast<Channel>(c));
          known = true;
        }
      }
      if (!known) {
        --position_;
        fail("unknown channel '" + std::string(name) + "' (expected X/Y/Z position or rotation)");
      }
    }
    skeleton.channel_count += static_cast<int>(count);
  }

  std::string source_;
  std::vector<Token> tokens_;
  std::size_t position_ = 0;
  std::unordered_set<std::string> joint_names_;  // of the hierarchy so far
};

}  // namespace

namespace {

// Where each KIT joint comes from in a parsed hierarchy: a joint's origin or its End Site.
struct KitSource {
  std::size_t joint = 0;
  bool end_site = false;
};

// How a skeleton map fits a hierarchy: every KIT joint's source, or the first KIT joint it
// could not place.
struct SkeletonMatch {
  std::array<KitSource, kit::kJointCount> sources{};
  std::string missing;  // "no 'Hips' for root", empty when the map fits
};

SkeletonMatch match_skeleton(const BvhSkeleton& skeleton, const SkeletonMap& map) {
  SkeletonMatch match;
  for (std::size_t k = 0; k < match.sources.size(); ++k) {
    bool found = false;
    for (const std::string& wanted : map.joints[k]) {
      const bool end_site = wanted.size() > 4 && wanted.ends_with(".end");
      const std::string_view name =
          end_site ? std::string_view(wanted).substr(0, wanted.size() - 4) : wanted;
      for (std::size_t b = 0; b < skeleton.joints.size() && !found; ++b) {
        const BvhJoint& joint = skeleton.joints[b];
        if (without_namespace(joint.name) != name || (end_site && !joint.end_site)) continue;
        match.sources[k] = {b, end_site};
        found = true;
      }
      if (found) break;
    }
    if (!found) {
      match.missing =
          "no " + join(map.joints[k], " or ") + " for " + std::string(kit::kJointNames[k]);
      return match;
    }
  }
  return match;
}

[[noreturn]] void no_skeleton_fits(const BvhSkeleton& skeleton,
                                   const std::vector<SkeletonMap>& skeletons,
                                   const std::vector<std::string>& misses,
                                   const std::string& source) {
  std::vector<std::string> found, tried;
  for (const BvhJoint& joint : skeleton.joints) found.push_back(joint.name);
  for (std::size_t i = 0; i < skeletons.size(); ++i) {
    const SkeletonMap& map = skeletons[i];
    tried.push_back(map.name + " (" + (map.source.empty() ? "" : map.source + ": ") + misses[i] +
                    ")");
  }
  throw InputError(source, "its joints match no known skeleton; it has " + join(found) +
                               "; tried " + join(tried) +
                               " (a skeleton map file names a joint for each KIT joint)");
}

// The one skeleton map that fits the hierarchy, with where each KIT joint comes from.
struct ChosenSkeleton {
  const SkeletonMap* map = nullptr;
  std::array<KitSource, kit::kJointCount> sources{};
};

// The only map in `skeletons` that fits; InputError when two fit or none does (naming the first
// missing KIT joint when the KIT naming alone was tried).
ChosenSkeleton choose_skeleton(const BvhSkeleton& skeleton,
                               const std::vector<SkeletonMap>& skeletons,
                               const std::string& source) {
  ChosenSkeleton chosen;
  std::vector<std::string> misses;
  for (const SkeletonMap& map : skeletons) {
    SkeletonMatch match = match_skeleton(skeleton, map);
    misses.push_back(match.missing);
    if (!match.missing.empty()) continue;
    if (chosen.map) {
      throw InputError(source, "its joints fit both skeleton '" + chosen.map->name + "' and '" +
                                   map.name + "'; name the skeleton to read it with");
    }
    chosen.map = &map;
    chosen.sources = match.sources;
  }
  if (!chosen.map) {
    if (skeletons.size() == 1 && skeletons.front().source.empty()) {
      // The KIT naming alone: name the first KIT joint missing, as before skeleton maps.
      for (const auto name : kit::kJointNames) {
        if (std::none_of(skeleton.joints.begin(), skeleton.joints.end(),
                         [&](const BvhJoint& j) { return without_namespace(j.name) == name; })) {
          throw InputError(source,
                           "KIT joint '" + std::string(name) + "' is not in the BVH hierarchy");
        }
      }
    }
    no_skeleton_fits(skeleton, skeletons, misses, source);
  }
  return chosen;
}

}  // namespace

Motion parse_motion_bvh(std::string_view text, const std::string& source,
                        const std::vector<SkeletonMap>& skeletons, std::string* skeleton_used) {
  for (const SkeletonMap& map : skeletons) {
    if (!std::isfinite(map.mm_per_unit) || map.mm_per_unit <= 0) {
      throw InputError(source, "millimetres per BVH unit must be a positive number, got " +
                                   format_number(map.mm_per_unit));
    }
  }
  BvhParser parser(text, source);
  const BvhSkeleton skeleton = parser.hierarchy();
  const ChosenSkeleton chosen = choose_skeleton(skeleton, skeletons, source);
  int frames = 0;
  double frame_time = 0;
  const std::vector<double> values = parser.motion(skeleton, frames, frame_time);
  if (!parser.at_end()) parser.fail("unexpected text after the last frame");
  Motion motion(frames, 1.0 / frame_time);
  std::vector<Vec3> positions;
  std::vector<Mat3> rotations;
  for (int f = 0; f < frames; ++f) {
    forward_kinematics(skeleton,
                       values.data() + static_cast<std::size_t>(f) *
                                           static_cast<std::size_t>(skeleton.channel_count),
                       positions, rotations);
    for (int j = 0; j < kit::kJointCount; ++j) {
      const KitSource& from = chosen.sources[static_cast<std::size_t>(j)];
      Vec3 p = positions[from.joint];
      if (from.end_site) p += rotations[from.joint] * *skeleton.joints[from.joint].end_site;
      motion.set_joint(f, j, p * chosen.map->mm_per_unit);
    }
  }
  if (chosen.map->face_forward) face_forward_at_frame_zero(motion);
  motion.validate(source);
  if (skeleton_used) *skeleton_used = chosen.map->name;
  return motion;
}

Motion parse_motion_bvh(std::string_view text, const std::string& source, double mm_per_unit) {
  SkeletonMap kit = kit_skeleton_map();
  kit.mm_per_unit = mm_per_unit;
  return parse_motion_bvh(text, source, {kit});
}

}  // namespace jl2p
