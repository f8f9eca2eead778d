# The PyTorch cross-check (bench/torch_reference.py) on a tiny fresh model of each kind (JL2P,
# sequence and plan: about 15 s on 2 cores).
# Skipped (exit 77) when Debian's /usr/bin/python3 cannot import torch (python3-torch).
# jl2p_model_reference_dump is built with the benchmarks (bench/CMakeLists.txt).
if(JL2P_BUILD_BENCHMARKS)
  add_test(NAME torch_cross_check
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/torch_cross_check.sh
                   $<TARGET_FILE:jl2p_model_reference_dump>
                   ${PROJECT_SOURCE_DIR}/bench/torch_reference.py)
  set_tests_properties(torch_cross_check PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120
                                                    LABELS torch_cross_check)
endif()
