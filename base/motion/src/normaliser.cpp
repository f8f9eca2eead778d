#include "jl2p/motion/normaliser.hpp"

#include <cmath>

#include "jl2p/util/error.hpp"

namespace jl2p {
namespace {

constexpr const char* kMagic = "JL2PNORM";
constexpr std::uint32_t kVersion = 1;
constexpr double kEpsilon = 1e-8;
constexpr double kZeroVariance = 1e-30;

}  // namespace

FeatureNormaliser::FeatureNormaliser(Eigen::Matrix<double, 1, kFeatureDim> mean,
                                     Eigen::Matrix<double, 1, kFeatureDim> variance)
    : mean_(std::move(mean)), variance_(std::move(variance)) {
  for (int d = 0; d < kFeatureDim; ++d) {
    if (!std::isfinite(mean_(d)) || !std::isfinite(variance_(d)) || variance_(d) < 0) {
      throw InputError("normaliser",
                       "dimension " + feature_names()[static_cast<std::size_t>(d)] +
                           ": mean and variance must be finite and the variance >= 0");
    }
    if (variance_(d) == 0) variance_(d) = kZeroVariance;
  }
}

FeatureNormaliser FeatureNormaliser::fit(const std::vector<FeatureMatrix>& split) {
  // Two passes in double: mean first, then the population variance around it.
  Eigen::Matrix<double, 1, kFeatureDim> sum = Eigen::Matrix<double, 1, kFeatureDim>::Zero();
  double count = 0;
  for (const auto& features : split) {
    sum += features.colwise().sum();
    count += static_cast<double>(features.rows());
  }
  if (count == 0) throw InputError("normaliser", "the training split has no frames to fit on");
  const Eigen::Matrix<double, 1, kFeatureDim> mean = sum / count;
  Eigen::Matrix<double, 1, kFeatureDim> squares = Eigen::Matrix<double, 1, kFeatureDim>::Zero();
  for (const auto& features : split)
    squares += (features.rowwise() - mean).array().square().matrix().colwise().sum();
  return FeatureNormaliser(mean, squares / count);
}

Eigen::Matrix<double, 1, kFeatureDim> FeatureNormaliser::scale() const {
  return (variance_.array().sqrt() + kEpsilon).matrix();
}

FeatureMatrix FeatureNormaliser::normalise(const FeatureMatrix& features) const {
  return ((features.rowwise() - mean_).array().rowwise() / scale().array()).matrix();
}

FeatureMatrix FeatureNormaliser::denormalise(const FeatureMatrix& normalised) const {
  return ((normalised.array().rowwise() * scale().array()).matrix().rowwise() + mean_);
}

void FeatureNormaliser::write(BinaryWriter& writer) const {
  writer.put<std::uint32_t>(kFeatureDim);
  writer.put_array<double>(std::span<const double>(mean_.data(), kFeatureDim));
  writer.put_array<double>(std::span<const double>(variance_.data(), kFeatureDim));
}

FeatureNormaliser FeatureNormaliser::read(BinaryReader& reader) {
  const auto dim = reader.get<std::uint32_t>("normaliser dimension");
  if (dim != kFeatureDim)
    reader.fail("normaliser has " + std::to_string(dim) + " dimensions, expected 68");
  const auto mean = reader.get_array<double>("normaliser mean");
  const auto variance = reader.get_array<double>("normaliser variance");
  if (mean.size() != kFeatureDim || variance.size() != kFeatureDim)
    reader.fail("normaliser arrays are not 68 long");
  try {
    return FeatureNormaliser(
        Eigen::Map<const Eigen::Matrix<double, 1, kFeatureDim>>(mean.data()),
        Eigen::Map<const Eigen::Matrix<double, 1, kFeatureDim>>(variance.data()));
  } catch (const InputError& e) {
    reader.fail(e.what());
  }
}

void FeatureNormaliser::save(const std::filesystem::path& path, Overwrite overwrite) const {
  BinaryWriter writer;
  write(writer);
  writer.write_file(path, kMagic, kVersion, overwrite);
}

FeatureNormaliser FeatureNormaliser::load(const std::filesystem::path& path) {
  BinaryReader reader = BinaryReader::open(path, kMagic, kVersion);
  FeatureNormaliser normaliser = read(reader);
  reader.expect_end();
  return normaliser;
}

}  // namespace jl2p
