# jl2p_core: the machine-learning side: the KIT-ML data and the procedural corpus (data), text,
# neural-network layers, the JL2P and sequence models, training, generation and evaluation.
jl2p_add_library(jl2p_core
  SOURCES
    src/data/annotations.cpp
    src/data/checker.cpp
    src/data/command_phrasing.cpp
    src/data/corpus.cpp
    src/data/dataset.cpp
    src/data/humanml3d.cpp
    src/data/kit_phrasing.cpp
    src/data/kit_release.cpp
    src/data/meaning.cpp
    src/data/procedural.cpp
    src/data/synth.cpp
  PUBLIC_DEPS jl2p_base
  PRIVATE_DEPS ZLIB::ZLIB nlohmann_json::nlohmann_json PkgConfig::LIBZIP Stemmer::Stemmer)

# Text (tokeniser, vocabulary), neural-network layers (hand-written forward/backward) and the
# JL2P model.
target_sources(jl2p_core PRIVATE
  src/nn/allocator.cpp
  src/nn/kernels/dispatch.cpp
  src/nn/kernels/kernel_set_generic.cpp
  src/nn/embedding.cpp
  src/nn/gru.cpp
  src/nn/linear.cpp
  src/nn/loss.cpp
  src/nn/lstm.cpp
  src/nn/optimizer.cpp
  src/nn/packed_sequences.cpp
  src/nn/parameter_io.cpp
  src/nn/parameters.cpp
  src/model/command_parser.cpp
  src/model/command_reader.cpp
  src/model/generate.cpp
  src/model/model_file.cpp
  src/model/motion_plan.cpp
  src/model/parser_training.cpp
  src/model/plan_decoder.cpp
  src/model/text_to_motion.cpp
  src/model/jl2p_model.cpp
  src/model/sequence_model.cpp
  src/model/trainer.cpp
  src/model/training_step.cpp
  src/text/lexicon.cpp
  src/text/tokenizer.cpp
  src/text/vocabulary.cpp
  src/text/word_vectors.cpp
  src/text/wordnet.cpp)

# The dispatched kernel sets (jl2p/nn/kernels.hpp): on x86-64 each AVX set is one unit built for
# its own micro-architecture level; nothing else in the program uses those instructions
# (scripts/check-isa.sh). Always -O3, whatever the build type: the library functions they call
# inline (std::min, ...) are then inlined, never emitted as a copy the linker could hand to
# generic code.
if(JL2P_KERNELS_X86)
  target_sources(jl2p_core PRIVATE src/nn/kernels/kernel_set_avx2.cpp
                                   src/nn/kernels/kernel_set_avx512.cpp)
  target_compile_definitions(jl2p_core PUBLIC JL2P_KERNELS_X86)
  set_source_files_properties(src/nn/kernels/kernel_set_avx2.cpp
                              PROPERTIES COMPILE_OPTIONS "-march=x86-64-v3;-O3")
  set(avx512_options -march=x86-64-v4 -O3)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # GCC 12's own AVX-512 headers trip -Wuninitialized and -Wmaybe-uninitialized once inlined
    # (GCC bug 105593, fixed in 13): off for this unit only.
    list(APPEND avx512_options -Wno-uninitialized -Wno-maybe-uninitialized)
  endif()
  set_source_files_properties(src/nn/kernels/kernel_set_avx512.cpp
                              PROPERTIES COMPILE_OPTIONS "${avx512_options}")
endif()

if(JL2P_BUILD_TESTS)
  add_subdirectory(tests)
endif()

option(JL2P_FUZZ "Build the libFuzzer targets of the file readers (clang only)" OFF)
# The fuzz targets (fuzz/) are added by the top-level CMakeLists.txt after hw: the YAML
# readers of robots and hardware configs live in retarget and hw.

# Evaluation: APE/PCK metrics, the paired t-test, command following (jl2p eval, jl2p ablate).
target_sources(jl2p_core PRIVATE
  src/eval/ablation.cpp
  src/eval/command_following.cpp
  src/eval/command_list.cpp
  src/eval/evaluate.cpp
  src/eval/metrics.cpp
  src/eval/report.cpp
  src/eval/t_test.cpp)
