# jl2p_data: what a sentence means (meaning, the defaults of what it leaves unsaid, the held-out
# combinations), the KIT-ML and HumanML3D readers, dataset files and the corpus manifest.
jl2p_add_library(jl2p_data
  SOURCES
    src/annotations.cpp
    src/clause_defaults.cpp
    src/corpus_files.cpp
    src/dataset.cpp
    src/held_out.cpp
    src/humanml3d.cpp
    src/kit_release.cpp
    src/meaning.cpp
  PUBLIC_DEPS jl2p_text jl2p_motion
  PRIVATE_DEPS nlohmann_json::nlohmann_json PkgConfig::LIBZIP)

if(JL2P_BUILD_TESTS)
  jl2p_add_test(jl2p_data_tests
    SOURCES
      tests/annotations_test.cpp
      tests/clause_defaults_test.cpp
      tests/dataset_test.cpp
      tests/fuzz_regression_test.cpp
      tests/kit_sources_test.cpp
    DEPS jl2p_data jl2p_corpus jl2p_fuzz_readers PkgConfig::LIBZIP)
endif()
