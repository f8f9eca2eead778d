// The network size the model tests check gradients on: small enough for finite differences.
#pragma once

#include "jl2p/model/jl2p_model.hpp"

namespace jl2p::model::testing {

// 7 words, embedding 3, hidden 4, two LSTM layers, 5 features.
inline Jl2pConfig tiny_config() {
  Jl2pConfig config;
  config.vocabulary_size = 7;
  config.embedding_dim = 3;
  config.hidden_size = 4;
  config.sentence_layers = 2;
  config.feature_dim = 5;
  return config;
}

}  // namespace jl2p::model::testing
