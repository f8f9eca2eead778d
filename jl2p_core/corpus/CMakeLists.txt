# jl2p_corpus: the procedural motion-language corpus (animation on the KIT skeleton, phrasing in
# the corpus's, KIT-ML's and robot operators' styles, samples) and the corpus builders (`jl2p data
# synth`, `import-kit`, `import-humanml3d`).
jl2p_add_library(jl2p_corpus
  SOURCES
    src/arm_actions.cpp
    src/body_actions.cpp
    src/command_phrasing.cpp
    src/corpus.cpp
    src/kit_phrasing.cpp
    src/procedural.cpp
    src/synth.cpp
  PUBLIC_DEPS jl2p_data
  PRIVATE_DEPS jl2p_checker nlohmann_json::nlohmann_json)

if(JL2P_BUILD_TESTS)
  jl2p_add_test(jl2p_corpus_tests
    SOURCES
      tests/arm_actions_test.cpp
      tests/body_actions_test.cpp
      tests/phrasing_test.cpp
      tests/procedural_test.cpp
    DEPS jl2p_corpus jl2p_checker)
endif()
