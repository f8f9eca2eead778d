# jl2p_core: the machine-learning side, one library per folder, in the order they build on each
# other (each lists what it uses; the top CMakeLists.txt forbids the rest):
#   text      tokeniser, vocabulary, lexicon (stems, WordNet), word vectors
#   nn        neural-network layers with hand-written forward/backward, dispatched kernels
#   data      what sentences mean (meaning, clause defaults, held-out combinations), the KIT-ML
#             and HumanML3D readers, dataset files and the corpus folder's manifest
#   checker   what a motion shows, judged against a meaning (the command checker)
#   corpus    the procedural corpus (animation, phrasing, samples) and the corpus builders
#   model     the JL2P, sequence and plan models and inference (TextToMotion): what `run` links
#   training  the trainer, its steps, the command parser's training, data parallelism
#   eval      APE/PCK metrics, the t-test, command following, reports, ablation, robot view
add_subdirectory(text)
add_subdirectory(nn)
add_subdirectory(data)
add_subdirectory(checker)
add_subdirectory(corpus)
add_subdirectory(model)
add_subdirectory(training)
add_subdirectory(eval)

# Every library of the machine-learning side, for the `jl2p` tool and tests that use all of it.
add_library(jl2p_core INTERFACE)
target_link_libraries(jl2p_core INTERFACE jl2p_text jl2p_nn jl2p_data jl2p_checker jl2p_corpus
                                          jl2p_model jl2p_training jl2p_eval)
