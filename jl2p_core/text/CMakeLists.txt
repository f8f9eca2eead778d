# jl2p_text: tokeniser, vocabulary, lexicon (Snowball stems, WordNet) and word vectors.
jl2p_add_library(jl2p_text
  SOURCES
    src/lexicon.cpp
    src/tokenizer.cpp
    src/vocabulary.cpp
    src/word_vectors.cpp
    src/wordnet.cpp
  PUBLIC_DEPS jl2p_util
  PRIVATE_DEPS ZLIB::ZLIB Stemmer::Stemmer)

if(JL2P_BUILD_TESTS)
  jl2p_add_test(jl2p_text_tests
    SOURCES
      tests/lexicon_test.cpp
      tests/tokenizer_test.cpp
      tests/vocabulary_test.cpp
      tests/word_vectors_test.cpp
    DEPS jl2p_text ZLIB::ZLIB)
endif()
