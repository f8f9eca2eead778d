# jl2p_training: the trainer (its config, batches, curriculum, checkpoints), the training steps
# of each model, the command parser's training, and the data-parallel interface MPI fills in.
jl2p_add_library(jl2p_training
  SOURCES
    src/batches.cpp
    src/checkpoint.cpp
    src/parser_training.cpp
    src/trained_model.cpp
    src/trainer.cpp
    src/trainer_config.cpp
    src/training_step.cpp
  PUBLIC_DEPS jl2p_model
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

if(JL2P_BUILD_TESTS)
  jl2p_add_test(jl2p_training_tests
    SOURCES
      tests/data_parallel_test.cpp
      tests/parse_accuracy_test.cpp
      tests/plan_model_test.cpp
      tests/trainer_test.cpp
    DEPS jl2p_training jl2p_corpus nlohmann_json::nlohmann_json
    ONE_PROCESS_SUITES PlanModelTest)  # its fixture trains a plan model
  # The tests read the shipped model file (a version 1 file must still load).
  target_compile_definitions(jl2p_training_tests PRIVATE JL2P_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
