// `monopod sweep ... --mpi` in a monopod built without MPI (MONOPOD_MPI=OFF): one clear line.
#include <stdexcept>

#include "sweep.hpp"

namespace monopod::cli {

void run_sweep_mpi(const SweepJob&) {
  throw std::invalid_argument(
      "sweep --mpi: this monopod was built without MPI; install OpenMPI (libopenmpi-dev, openmpi-bin) and "
      "configure with -DMONOPOD_MPI=ON, or leave --mpi out to sweep on this machine's threads");
}

}  // namespace monopod::cli
