#include "app/studies/cluster/world.h"

#include "app/studies/cluster/protocol.h"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#ifdef FLUIDBED_MPI
#include <fcntl.h>
#include <mpi.h>
#include <unistd.h>
#endif

namespace app::cluster {
namespace {

int world_rank = 0, world_size = 1, local_size = 1;

int env_int(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : 0;
}

}  // namespace

bool launched_by_mpi() {
  return env_int("OMPI_COMM_WORLD_SIZE") > 1 || env_int("PMI_SIZE") > 1 ||
         std::getenv("PMIX_RANK") != nullptr;
}

#ifdef FLUIDBED_MPI

bool available() { return true; }

void join(int& argc, char**& argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  if (provided < MPI_THREAD_FUNNELED)
    throw std::runtime_error(
        "this MPI library cannot run threads beside MPI (MPI_THREAD_FUNNELED); rebuild "
        "against Open MPI or run without mpirun");
  MPI_Comm_rank(MPI_COMM_WORLD, &world_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world_size);
  MPI_Comm here;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, world_rank, MPI_INFO_NULL, &here);
  MPI_Comm_size(here, &local_size);
  MPI_Comm_free(&here);
  if (world_rank > 0 && std::getenv("FLUIDBED_MPI_VERBOSE") == nullptr) {
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) {
      ::dup2(null, 1);
      ::dup2(null, 2);
      ::close(null);
    }
  }
}

void leave() {
  int joined = 0, finished = 0;
  MPI_Initialized(&joined);
  MPI_Finalized(&finished);
  if (!joined || finished) return;
  if (world_rank == 0)
    for (int r = 1; r < world_size; ++r) detail::send_code(r, detail::kDone);
  MPI_Finalize();
}

#else

bool available() { return false; }

void join(int&, char**&) {
  throw std::runtime_error(
      "this fluidbed was built without MPI; install libopenmpi-dev and rebuild (FLUIDBED_MPI=ON)");
}

void leave() {}

#endif

bool active() { return world_size > 1; }
int rank() { return world_rank; }
int size() { return world_size; }
int ranks_here() { return local_size; }

std::string describe() {
  if (world_size <= 1) return "";
  return std::to_string(world_size) + " MPI ranks (" + std::to_string(local_size) +
         " on this machine)";
}

}  // namespace app::cluster
