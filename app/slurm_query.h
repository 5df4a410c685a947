// What the cluster says of itself and of a job, where Slurm's commands are on PATH: the largest
// node's CPUs, MaxArraySize, and the state of an array's tasks in the queue. Every query is
// optional: without Slurm (a laptop writing a script for a cluster) the answer is "unknown".
#pragma once

#include <map>
#include <optional>
#include <string>

namespace battswarm {

// The most CPUs of any node (`sinfo -h -o %c`), or nullopt when sinfo is missing or fails.
std::optional<int> slurm_max_node_cpus();

// MaxArraySize from `scontrol show config`: array indices must stay below it.
std::optional<int> slurm_max_array_size();

// The queue's tasks of array job `job_id` (digits): task id -> state (PENDING, RUNNING, ...), from
// `squeue -h -r --me`; a task that left the queue is not in it. nullopt when squeue is missing or fails.
std::optional<std::map<int, std::string>> slurm_queued_tasks(const std::string& job_id);

}  // namespace battswarm
