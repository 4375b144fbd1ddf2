#pragma once
// MPI is started only by the subcommands that use it (SPH runs and campaigns); the rest of the program
// asks these functions and gets one rank when MPI was never started.
namespace tsesim {

// Initialises MPI if it has not been; safe to call more than once. Finalised at exit.
void ensure_mpi();
int mpi_rank();
int mpi_size();
// Only rank 0 writes files and prints summaries.
inline bool is_output_rank() { return mpi_rank() == 0; }

}  // namespace tsesim
