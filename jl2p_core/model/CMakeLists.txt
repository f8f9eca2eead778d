# jl2p_model: the JL2P, sequence and plan models, their model file, and inference from a
# sentence to a motion (TextToMotion): all that `jl2p run` and the ROS node need of the
# machine-learning side.
jl2p_add_library(jl2p_model
  SOURCES
    src/clause_factors.cpp
    src/command_parser.cpp
    src/command_reader.cpp
    src/generate.cpp
    src/jl2p_model.cpp
    src/model_file.cpp
    src/motion_plan.cpp
    src/plan_decoder.cpp
    src/sequence_model.cpp
    src/text_to_motion.cpp
  PUBLIC_DEPS jl2p_data jl2p_nn
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

if(JL2P_BUILD_TESTS)
  # The gradient checks run the models' backward passes, which the training library holds.
  jl2p_add_test(jl2p_model_tests
    SOURCES
      tests/command_parser_test.cpp
      tests/command_reader_test.cpp
      tests/jl2p_model_test.cpp
      tests/model_file_test.cpp
      tests/plan_decoder_test.cpp
      tests/sequence_model_test.cpp
      tests/text_to_motion_test.cpp
    DEPS jl2p_model jl2p_training jl2p_corpus)
  # The shipped models (models/) the model file's tests load.
  target_compile_definitions(jl2p_model_tests PRIVATE JL2P_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
