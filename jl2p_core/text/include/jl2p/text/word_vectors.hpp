// Pre-trained word vectors (word2vec, fastText, GloVe) for the sentence encoder's embedding.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "jl2p/text/vocabulary.hpp"

namespace jl2p::text {

struct WordVectors {
  std::size_t dim = 0;
  std::size_t words_in_file = 0;
  // Only the wanted words that the file has.
  std::unordered_map<std::string, std::vector<float>> vectors;
};

// Reads the vectors of the `wanted` words (lower-case tokens) from a pre-trained file, gzip-
// compressed or not (".gz" is detected from the content):
//   - word2vec binary (name ending in ".bin" or ".bin.gz", e.g.
//     GoogleNews-vectors-negative300.bin.gz): a "count dim" text line, then per word the word,
//     a space and dim little-endian float32;
//   - text: word2vec/fastText ".vec" (a "count dim" first line) or GloVe (no header), one
//     "word v1 ... vdim" line per word.
// A wanted word takes the file word equal to it, else the first file word equal to it once
// lower-cased (GoogleNews is case-sensitive and sorted by frequency). Only the wanted vectors
// are kept, so a 3.6 GB file needs ~1 KB per vocabulary word. A malformed file is an
// InputError naming it and the line or word.
WordVectors load_word_vectors(const std::filesystem::path& path,
                              const std::unordered_set<std::string>& wanted);

// The words whose vectors fill_embedding_table may use: the vocabulary's and their base forms.
std::unordered_set<std::string> words_to_load(const Vocabulary& vocabulary);

struct EmbeddingCoverage {
  std::size_t exact = 0;             // words with their own vector
  std::size_t base_form = 0;         // words given the vector of a base form ("walking" -> "walk")
  std::vector<std::string> unknown;  // words given the <unk> vector
  // Fraction of the vocabulary's words (<pad>, <unk> excluded) with a vector of their own or
  // of a base form.
  double covered_fraction() const;
  // "vocabulary coverage: 97.5% (380 exact, 10 by base form, 10 unknown: foo, bar, ...)"
  std::string summary() const;
};

// Fills an embedding table (dim x vocabulary.size(), column = token id): <pad> gets zeros,
// every word its vector, else the vector of its first base form found, else the <unk> vector,
// one fixed random vector (uniform in +-0.25, deterministic for `seed`) shared by every unknown
// word as in the authors' code. The table's rows must equal vectors.dim.
EmbeddingCoverage fill_embedding_table(const Vocabulary& vocabulary, const WordVectors& vectors,
                                       Eigen::Ref<Eigen::MatrixXf> table, std::uint64_t seed);

}  // namespace jl2p::text
