// Z-normalisation of feature vectors, fitted on a training split and saved with the model.
//
// mean and population variance per dimension; x' = (x - mean) / (1e-8 + sqrt(var)), a zero
// variance padded to 1e-30 (the JL2P authors' formula).
#pragma once

#include <filesystem>
#include <vector>

#include "jl2p/motion/features.hpp"
#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/binary_file.hpp"

namespace jl2p {

class FeatureNormaliser {
 public:
  FeatureNormaliser() = default;
  FeatureNormaliser(Eigen::Matrix<double, 1, kFeatureDim> mean,
                    Eigen::Matrix<double, 1, kFeatureDim> variance);

  // Over every frame of every motion of the split; InputError if there are no frames.
  static FeatureNormaliser fit(const std::vector<FeatureMatrix>& split);

  FeatureMatrix normalise(const FeatureMatrix& features) const;
  FeatureMatrix denormalise(const FeatureMatrix& normalised) const;

  const Eigen::Matrix<double, 1, kFeatureDim>& mean() const { return mean_; }
  const Eigen::Matrix<double, 1, kFeatureDim>& variance() const { return variance_; }
  Eigen::Matrix<double, 1, kFeatureDim> scale() const;  // 1e-8 + sqrt(var)

  // Inside another file (a model checkpoint): dimension, means, variances.
  void write(BinaryWriter& writer) const;
  static FeatureNormaliser read(BinaryReader& reader);
  // As its own file: magic "JL2PNORM", version 1.
  void save(const std::filesystem::path& path, Overwrite overwrite) const;
  static FeatureNormaliser load(const std::filesystem::path& path);

 private:
  Eigen::Matrix<double, 1, kFeatureDim> mean_ = Eigen::Matrix<double, 1, kFeatureDim>::Zero();
  Eigen::Matrix<double, 1, kFeatureDim> variance_ = Eigen::Matrix<double, 1, kFeatureDim>::Ones();
};

}  // namespace jl2p
