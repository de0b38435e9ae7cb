#include "Distribution.h"

#include <cstdlib>
#include <iostream>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Text.h"

#ifdef GRATIN_HAVE_MPI
#include <mpi.h>
#endif

namespace gratin::cli {
namespace {

int environmentInteger(const char* name, int fallback) {
    const char* text = std::getenv(name);
    int value = 0;
    return text && parseInt(text, value) ? value : fallback;
}

}  // namespace

Distribution::Distribution(const std::optional<std::string>& shard) {
    // Open MPI's mpirun, a PMIx launcher (srun with Open MPI), MPICH's Hydra.
    const bool launchedByMpirun = environmentInteger("OMPI_COMM_WORLD_SIZE", 1) > 1 ||
                                  environmentInteger("PMIX_SIZE", 1) > 1 ||
                                  environmentInteger("PMI_SIZE", 1) > 1;
    if (launchedByMpirun) {
        if (shard) throw Error("--shard splits a job array; under mpirun the ranks split the work");
#ifdef GRATIN_HAVE_MPI
        MPI_Init(nullptr, nullptr);
        MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
        MPI_Comm_size(MPI_COMM_WORLD, &m_size);
        m_localRank = environmentInteger(
            "OMPI_COMM_WORLD_LOCAL_RANK",
            environmentInteger("MPI_LOCALRANKID", environmentInteger("SLURM_LOCALID", m_rank)));
        m_mpi = true;
        return;
#else
        throw Error("this gratin was built without MPI (install libopenmpi-dev and rebuild)");
#endif
    }
    if (shard) {
        const auto slash = shard->find('/');
        int k = -1, n = 0;
        if (slash == std::string::npos || !parseInt(shard->substr(0, slash).c_str(), k) ||
            !parseInt(shard->substr(slash + 1).c_str(), n) || n < 1 || k < 0 || k >= n)
            throw Error("--shard expects K/N with 0 <= K < N, got '" + *shard + "'");
        m_rank = k;
        m_size = n;
        return;
    }
    // A Slurm job array: its task id counted from the array's first.
    const int count = environmentInteger("SLURM_ARRAY_TASK_COUNT", 0);
    if (count > 1) {
        m_rank = environmentInteger("SLURM_ARRAY_TASK_ID", 0) -
                 environmentInteger("SLURM_ARRAY_TASK_MIN", 0);
        m_size = count;
        if (m_rank < 0 || m_rank >= m_size)
            throw Error(
                "SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN is not below "
                "SLURM_ARRAY_TASK_COUNT: an array with steps is not supported");
    }
}

Distribution::~Distribution() {
#ifdef GRATIN_HAVE_MPI
    if (m_mpi) MPI_Finalize();
#endif
}

std::string Distribution::describe() const {
    if (!distributed()) return "";
    return std::string(m_mpi ? "rank " : "shard ") + std::to_string(m_rank) + " of " +
           std::to_string(m_size);
}

long Distribution::sumOnRoot(long value) const {
#ifdef GRATIN_HAVE_MPI
    if (m_mpi) {
        long sum = 0;
        MPI_Reduce(&value, &sum, 1, MPI_LONG, MPI_SUM, 0, MPI_COMM_WORLD);
        return sum;
    }
#endif
    return value;
}

bool Distribution::anyOf(bool value) const {
#ifdef GRATIN_HAVE_MPI
    if (m_mpi) {
        int mine = value ? 1 : 0, any = 0;
        MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
        return any != 0;
    }
#endif
    return value;
}

void Distribution::abort(const std::string& why) const {
    std::cerr << "gratin render: " << describe() << ": " << why << "\n";
    std::cerr.flush();
#ifdef GRATIN_HAVE_MPI
    if (m_mpi) MPI_Abort(MPI_COMM_WORLD, 2);
#endif
    std::exit(2);
}

void Distribution::barrier() const {
#ifdef GRATIN_HAVE_MPI
    if (m_mpi) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

}  // namespace gratin::cli
