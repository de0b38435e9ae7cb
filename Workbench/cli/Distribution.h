#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace gratin::cli {

/**
 * @brief How a batch render's images are split between processes: with MPI (the process was
 *        started by mpirun: each rank takes every size-th image, starting at its rank), or as one
 *        shard K of N of a job array (`--shard K/N`, or Slurm's SLURM_ARRAY_TASK_ID and
 *        SLURM_ARRAY_TASK_COUNT), or alone. The split is by image index (frame, then variant),
 *        interleaved, so that every process gets a share of each frame's variants.
 */
class Distribution {
public:
    /**
     * @brief Joins MPI when started by an MPI launcher (Open MPI's OMPI_COMM_WORLD_SIZE, PMIx's
     *        PMIX_SIZE or PMI's PMI_SIZE above 1; a build without MPI then refuses), else takes @p
     * shard ("K/N", K from 0 to N-1) or Slurm's array variables.
     * @throws Error for a malformed shard, or a shard and MPI together.
     */
    explicit Distribution(const std::optional<std::string>& shard);
    ~Distribution();
    Distribution(const Distribution&) = delete;
    Distribution& operator=(const Distribution&) = delete;

    int rank() const { return m_rank; }
    int size() const { return m_size; }
    /** @brief The rank among the processes of this machine: which GPU to take. */
    int localRank() const { return m_localRank; }
    bool usesMpi() const { return m_mpi; }
    bool distributed() const { return m_size > 1; }
    bool mine(std::size_t image) const {
        return image % std::size_t(m_size) == std::size_t(m_rank);
    }
    /** @brief "rank 1 of 4" / "shard 1 of 4" / "". */
    std::string describe() const;

    /** @brief Across the MPI ranks (each calls it): the sum on rank 0 (elsewhere: 0). */
    long sumOnRoot(long value) const;
    /** @brief Across the MPI ranks: true when any rank's is. */
    bool anyOf(bool value) const;
    /** @brief Waits for every MPI rank. */
    void barrier() const;
    /** @brief Says @p why on standard error, then stops every MPI rank (exit status 2). */
    [[noreturn]] void abort(const std::string& why) const;

private:
    int m_rank = 0;
    int m_size = 1;
    int m_localRank = 0;
    bool m_mpi = false;
};

}  // namespace gratin::cli
