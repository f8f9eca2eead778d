// `mpirun -np N jl2p train`: the MPI job a training run is part of
// (jl2p/training/data_parallel.hpp). Built in when CMake finds MPI (JL2P_HAVE_MPI); without it, a
// program started by mpirun with more than one rank refuses to train instead of training N times
// into the same files.
#pragma once

#include <memory>
#include <string>

#include "jl2p/training/data_parallel.hpp"

namespace jl2p::cli {

// The rank count mpirun started this process with (Open MPI's or MPICH's environment), 0 when
// not started by mpirun.
long launched_rank_count();
// This process's rank in that job (0 when not started by mpirun).
long launched_rank();

// What `jl2p version` says: "built (Open MPI v4.1.4)" or "not built (...)".
std::string mpi_support();

// The ranks of the mpirun job this process was started in, joined here (MPI_Init) and left when
// the group ends (MPI_Finalize); nullptr when not started by mpirun or started with -np 1.
// RuntimeError if mpirun started it with more ranks but MPI is not built in.
std::unique_ptr<model::DataParallelGroup> join_training_job();

// Ends every rank of the job at once with `exit_code` (MPI_Abort): after an error one rank met
// alone (and printed), which the others, waiting for it, would never hear of. Returns only
// without MPI.
void abort_training_job(const model::DataParallelGroup& group, int exit_code);

}  // namespace jl2p::cli
