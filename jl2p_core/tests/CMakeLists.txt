jl2p_add_test(jl2p_core_data_tests
  SOURCES
    data/annotations_test.cpp
    data/checker_test.cpp
    data/dataset_test.cpp
    data/fuzz_regression_test.cpp
    data/kit_sources_test.cpp
    data/phrasing_test.cpp
    data/procedural_test.cpp
  DEPS jl2p_core PkgConfig::LIBZIP)

jl2p_add_test(jl2p_core_nn_tests
  SOURCES
    nn/gru_test.cpp
    nn/kernels_test.cpp
    nn/linear_embedding_test.cpp
    nn/loss_test.cpp
    nn/lstm_test.cpp
    nn/optimizer_test.cpp
    nn/packed_sequences_test.cpp
    nn/parameter_io_test.cpp
    nn/parameters_test.cpp
  DEPS jl2p_core)

jl2p_add_test(jl2p_core_model_tests
  SOURCES
    model/command_parser_test.cpp
    model/jl2p_model_test.cpp
    model/plan_decoder_test.cpp
    model/plan_model_test.cpp
    model/data_parallel_test.cpp
    model/sequence_model_test.cpp
    model/trainer_test.cpp
  DEPS jl2p_core nlohmann_json::nlohmann_json)

jl2p_add_test(jl2p_core_text_tests
  SOURCES
    text/lexicon_test.cpp
    text/tokenizer_test.cpp
    text/vocabulary_test.cpp
    text/word_vectors_test.cpp
  DEPS jl2p_core ZLIB::ZLIB)
target_compile_definitions(jl2p_core_data_tests PRIVATE JL2P_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../fuzz"
                                                   JL2P_FUZZ_REGRESSIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/fuzz_regressions")

jl2p_add_test(jl2p_core_eval_tests
  SOURCES
    eval/command_following_test.cpp
    eval/metrics_test.cpp
    eval/evaluate_test.cpp
    eval/t_test_test.cpp
    eval/report_test.cpp
  DEPS jl2p_core)
# The model tests read the shipped model file (a version 1 file must still load).
target_compile_definitions(jl2p_core_model_tests PRIVATE JL2P_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
