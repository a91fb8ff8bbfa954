// The MPI world a run is part of: started when mpirun, srun or another MPI launcher started this
// process (or --mpi asked for it), a world of one otherwise. Only this file and units.cpp speak
// MPI; a build without it (FLUIDBED_MPI off) has a world of one and runs everything as before.
#pragma once

#include <string>

namespace app::cluster {

// True when the environment says an MPI launcher started this process with more than one rank
// (Open MPI's OMPI_COMM_WORLD_SIZE, PMI_SIZE of MPICH and Slurm, PMIX_RANK of PMIx).
bool launched_by_mpi();

// Whether this build can join an MPI world.
bool available();

// Joins the MPI world (MPI_Init_thread, funnelled: only the main thread calls MPI). Ranks above 0
// write nothing to stdout and stderr (rank 0 reports for all) unless FLUIDBED_MPI_VERBOSE is set.
// Throws std::runtime_error when this build has no MPI.
void join(int& argc, char**& argv);

// Tells every other rank that rank 0 is done, then leaves the world; a no-op in a world of one.
// Called once, by main, when the command has ended (however it ended).
void leave();

bool active();  // joined a world of more than one rank
int rank();     // 0 in a world of one
int size();     // 1 in a world of one
// Ranks of this world on this machine (they share its cores), 1 in a world of one.
int ranks_here();
// What the world is, for reports: "3 MPI ranks (2 on this machine)", "" in a world of one.
std::string describe();

}  // namespace app::cluster
