#include "jl2p/text/word_vectors.hpp"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <random>
#include <sstream>

#include "jl2p/util/error.hpp"

namespace jl2p::text {
namespace {

// Buffered reading through zlib, which also reads uncompressed files as they are.
class GzReader {
 public:
  explicit GzReader(const std::filesystem::path& path) : path_(path) {
    // The same messages as util/read_file.hpp's read_file.
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(path.string(), "no such file");
    if (std::filesystem::is_directory(path, ec)) {
      throw InputError(path.string(), "is a directory, expected a file");
    }
    errno = 0;
    file_ = gzopen(path.c_str(), "rb");
    if (file_ == nullptr) {
      throw InputError(path.string(), std::string("cannot be read: ") +
                                          std::strerror(errno == 0 ? ENOMEM : errno));
    }
    buffer_.resize(1 << 20);
  }
  ~GzReader() { gzclose(file_); }
  GzReader(const GzReader&) = delete;
  GzReader& operator=(const GzReader&) = delete;

  // Next byte, or -1 at the end.
  int get() {
    if (pos_ == end_ && !refill()) return -1;
    return static_cast<unsigned char>(buffer_[pos_++]);
  }
  // Reads n bytes; false if the file ends first.
  bool read(char* out, std::size_t n) {
    while (n > 0) {
      if (pos_ == end_ && !refill()) return false;
      const std::size_t k = std::min(n, end_ - pos_);
      std::memcpy(out, buffer_.data() + pos_, k);
      pos_ += k, out += k, n -= k;
    }
    return true;
  }
  // A line without its '\n' ('\r' dropped too); false at the end of the file.
  bool line(std::string& out) {
    out.clear();
    int c = get();
    if (c < 0) return false;
    for (; c >= 0 && c != '\n'; c = get()) out += static_cast<char>(c);
    if (!out.empty() && out.back() == '\r') out.pop_back();
    return true;
  }

 private:
  bool refill() {
    const int n = gzread(file_, buffer_.data(), static_cast<unsigned>(buffer_.size()));
    if (n < 0) {
      int code = 0;
      throw InputError(path_.string(),
                       std::string("cannot be decompressed: ") + gzerror(file_, &code));
    }
    pos_ = 0;
    end_ = static_cast<std::size_t>(n);
    return n > 0;
  }
  std::filesystem::path path_;
  gzFile file_ = nullptr;
  std::vector<char> buffer_;
  std::size_t pos_ = 0, end_ = 0;
};

std::string lower(std::string_view word) {
  std::string out(word);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

std::vector<std::string_view> split_spaces(std::string_view text) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < text.size() && text[i] != ' ' && text[i] != '\t') ++i;
    if (i > start) fields.push_back(text.substr(start, i - start));
  }
  return fields;
}

template <typename T>
bool parse_number(std::string_view text, T& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

// Keeps a vector if its word is wanted: exact spelling wins over a lower-cased match.
class Collector {
 public:
  Collector(const std::unordered_set<std::string>& wanted, WordVectors& out)
      : wanted_(wanted), out_(out) {}
  void offer(std::string_view word, std::vector<float>&& vector) {
    std::string key(word);
    if (wanted_.contains(key)) {
      out_.vectors[key] = std::move(vector);
      exact_.insert(std::move(key));
      return;
    }
    key = lower(word);
    if (wanted_.contains(key) && !exact_.contains(key)) out_.vectors.try_emplace(key, vector);
  }

 private:
  const std::unordered_set<std::string>& wanted_;
  WordVectors& out_;
  std::unordered_set<std::string> exact_;
};

std::pair<std::size_t, std::size_t> parse_header(const std::string& line, bool& ok) {
  const std::vector<std::string_view> fields = split_spaces(line);
  std::size_t count = 0, dim = 0;
  ok = fields.size() == 2 && parse_number(fields[0], count) && parse_number(fields[1], dim) &&
       dim > 0;
  return {count, dim};
}

void load_binary(GzReader& in, const std::filesystem::path& path, Collector& collector,
                 WordVectors& out) {
  std::string header;
  bool ok = false;
  in.line(header);
  const auto [count, dim] = parse_header(header, ok);
  if (!ok) {
    throw InputError(path.string() + ":1",
                     "expected the word2vec header \"<word count> <dimension>\", got \"" +
                         header.substr(0, 60) + "\"");
  }
  out.dim = dim;
  std::vector<float> vector(dim);
  std::string word;
  for (std::size_t i = 0; i < count; ++i) {
    word.clear();
    int c = in.get();
    while (c == '\n' || c == ' ' || c == '\r') c = in.get();  // separator after the last vector
    for (; c >= 0 && c != ' '; c = in.get()) word += static_cast<char>(c);
    if (c < 0 || !in.read(reinterpret_cast<char*>(vector.data()), dim * sizeof(float))) {
      throw InputError(path.string(), "ends after " + std::to_string(i) + " of the " +
                                          std::to_string(count) + " words its header announces");
    }
    collector.offer(word, std::vector<float>(vector));
  }
  out.words_in_file = count;
}

void load_text(GzReader& in, const std::filesystem::path& path, Collector& collector,
               WordVectors& out) {
  std::string line;
  std::size_t line_number = 0;
  bool header_ok = false;
  std::size_t announced = 0;
  while (in.line(line)) {
    ++line_number;
    if (line_number == 1) {
      const auto [count, dim] = parse_header(line, header_ok);
      if (header_ok) {  // word2vec / fastText text
        announced = count;
        out.dim = dim;
        continue;
      }
    }
    const std::vector<std::string_view> fields = split_spaces(line);
    if (fields.empty()) continue;
    if (out.dim == 0) out.dim = fields.size() - 1;  // GloVe: the first line gives the size
    const std::string where = path.string() + ":" + std::to_string(line_number);
    if (out.dim == 0 || fields.size() != out.dim + 1) {
      throw InputError(where, "has " + std::to_string(fields.size() - 1) +
                                  " values after the word, expected " + std::to_string(out.dim));
    }
    std::vector<float> vector(out.dim);
    for (std::size_t k = 0; k < out.dim; ++k) {
      if (!parse_number(fields[k + 1], vector[k])) {
        throw InputError(where, "value " + std::to_string(k + 1) + " \"" +
                                    std::string(fields[k + 1]) + "\" is not a number");
      }
    }
    ++out.words_in_file;
    collector.offer(fields[0], std::move(vector));
  }
  if (header_ok && out.words_in_file != announced) {
    throw InputError(path.string(), "has " + std::to_string(out.words_in_file) +
                                        " words, its header announces " +
                                        std::to_string(announced));
  }
  if (out.dim == 0) throw InputError(path.string(), "holds no word vectors");
}

}  // namespace

WordVectors load_word_vectors(const std::filesystem::path& path,
                              const std::unordered_set<std::string>& wanted) {
  WordVectors out;
  Collector collector(wanted, out);
  GzReader in(path);
  const std::string name = path.filename().string();
  if (name.ends_with(".bin") || name.ends_with(".bin.gz")) {
    load_binary(in, path, collector, out);
  } else {
    load_text(in, path, collector, out);
  }
  return out;
}

std::unordered_set<std::string> words_to_load(const Vocabulary& vocabulary) {
  std::unordered_set<std::string> words;
  for (std::size_t id = 2; id < vocabulary.size(); ++id) {
    const std::string& w = vocabulary.word(static_cast<std::int32_t>(id));
    words.insert(w);
    for (std::string& base : base_forms(w)) words.insert(std::move(base));
  }
  return words;
}

double EmbeddingCoverage::covered_fraction() const {
  const std::size_t total = exact + base_form + unknown.size();
  return total == 0 ? 1.0 : static_cast<double>(exact + base_form) / static_cast<double>(total);
}

std::string EmbeddingCoverage::summary() const {
  std::ostringstream out;
  out.precision(1);
  out << std::fixed << "vocabulary coverage: " << 100 * covered_fraction() << "% (" << exact
      << " exact, " << base_form << " by base form, " << unknown.size() << " unknown";
  for (std::size_t i = 0; i < unknown.size() && i < 10; ++i) {
    out << (i == 0 ? ": " : ", ") << unknown[i];
  }
  if (unknown.size() > 10) out << ", ...";
  out << ")";
  return out.str();
}

EmbeddingCoverage fill_embedding_table(const Vocabulary& vocabulary, const WordVectors& vectors,
                                       Eigen::Ref<Eigen::MatrixXf> table, std::uint64_t seed) {
  if (table.rows() != static_cast<Eigen::Index>(vectors.dim) ||
      table.cols() != static_cast<Eigen::Index>(vocabulary.size())) {
    throw InputError("word vectors", "are " + std::to_string(vectors.dim) +
                                         "-dimensional but the model's embedding table is " +
                                         std::to_string(table.rows()) + " x " +
                                         std::to_string(table.cols()));
  }
  std::mt19937_64 rng(seed);
  Eigen::VectorXf unk(table.rows());
  for (Eigen::Index k = 0; k < unk.size(); ++k) {
    unk(k) = static_cast<float>((static_cast<double>(rng() >> 11) * 0x1.0p-53 * 2 - 1) * 0.25);
  }
  table.col(Vocabulary::kPad).setZero();
  table.col(Vocabulary::kUnk) = unk;
  EmbeddingCoverage coverage;
  const auto vector_of = [&](const std::string& w) -> const std::vector<float>* {
    const auto it = vectors.vectors.find(w);
    return it == vectors.vectors.end() ? nullptr : &it->second;
  };
  for (std::size_t id = 2; id < vocabulary.size(); ++id) {
    const std::string& w = vocabulary.word(static_cast<std::int32_t>(id));
    const std::vector<float>* v = vector_of(w);
    if (v != nullptr) {
      ++coverage.exact;
    } else {
      for (const std::string& base : base_forms(w)) {
        if ((v = vector_of(base)) != nullptr) break;
      }
      if (v != nullptr) {
        ++coverage.base_form;
      } else {
        coverage.unknown.push_back(w);
      }
    }
    const auto column = static_cast<Eigen::Index>(id);
    if (v != nullptr) {
      table.col(column) = Eigen::Map<const Eigen::VectorXf>(v->data(), table.rows());
    } else {
      table.col(column) = unk;
    }
  }
  return coverage;
}

}  // namespace jl2p::text
