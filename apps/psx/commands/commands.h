// The commands of psx, one file each (pipeline/ holds the pipeline's). Each returns its table
// (name, operands, options with their defaults) and the function that runs it; main.cpp
// dispatches on the name and prints the usage from the tables.
#ifndef PSX_COMMANDS_H
#define PSX_COMMANDS_H

#include "../cli.h"

#include <vector>

namespace psx_cli {

Command normals_command();
Command neighborhoods_command();
Command density_command();
Command curvature_command();
Command mls_command();
Command features_command();
Command denoise_command();
Command compare_command();
Command vsa_command();
Command pipeline_command();
Command grid_study_command();
Command grid_bench_command();

/// Every command, in the order of `psx --help`.
inline std::vector<Command> all_commands()
{
  return {normals_command(),  neighborhoods_command(), density_command(),  curvature_command(),
          mls_command(),      features_command(),      denoise_command(),  compare_command(),
          vsa_command(),      pipeline_command(),      grid_study_command(), grid_bench_command()};
}

} // namespace psx_cli

#endif // PSX_COMMANDS_H
