// battswarm: the command line. Dispatches a verb to its command; see `battswarm help`.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/lsan_suppressions.h"

namespace {

struct Verb {
  const char* name;
  int (*fn)(const battswarm::Args&);
  const char* usage;
};

const Verb kVerbs[] = {
    {"run", battswarm::cmd_run, "run CONFIG.yaml [-o DIR] [key=value ...]   one simulation"},
    {"check", battswarm::cmd_check, "check CONFIG.yaml [key=value ...]        validate only"},
    {"show", battswarm::cmd_show, "show CONFIG.yaml [key=value ...]         print the resolved config"},
    {"batch", battswarm::cmd_batch,
     "batch BATCH.yaml [-j N] [-o DIR] [--resume] [--shard K/N] [--reuse DIR...]   a sweep of runs"},
    {"merge", battswarm::cmd_merge, "merge [-o OUT] DIR...                    combine shard folders"},
    {"slurm", battswarm::cmd_slurm, "slurm BATCH.yaml --array N [-o DIR]      write an sbatch array script"},
    {"plot", battswarm::cmd_plot, "plot DIR [--figure NAME|all] [--format png,svg,pdf]   figures"},
    {"report", battswarm::cmd_report, "report DIR                               Markdown report"},
    {"render", battswarm::cmd_render, "render RUN_DIR [camera=...] [key=value ...]   re-render a run"},
};

void usage(FILE* out) {
  std::fprintf(out, "usage: battswarm VERB ...\n");
  for (const Verb& v : kVerbs) std::fprintf(out, "  battswarm %s\n", v.usage);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "help") || !std::strcmp(argv[1], "--help") ||
      !std::strcmp(argv[1], "-h")) {
    usage(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string verb = argv[1];
  const battswarm::Args args(argv + 2, argv + argc);
  for (const Verb& v : kVerbs) {
    if (verb != v.name) continue;
    try {
      return v.fn(args);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "battswarm %s: %s\n", v.name, e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "battswarm: unknown verb '%s'\n", verb.c_str());
  usage(stderr);
  return 2;
}
