#pragma once
// The exit status of the three programs (ftcsynth, ftccodegen, ftcsim), one list. Each main
// maps its outcome to exactly one of these (docs/decisions.md, "Exit status"):
//   0 kExitSuccess   done (ftcsim: the run was simulated, whatever its verdict)
//   1 kExitFailed    the work failed on the user's problem: a synthesis that misses its goals
//                    or stability (ftcsynth only)
//   2 kExitBadInput  bad input: command line, file, value, or an output path that cannot be
//                    written (io::InputError, std::system_error); nothing is written
//   3 kExitInternal  an internal error, a bug

namespace ftc::io {

enum ExitCode : int {
  kExitSuccess = 0,
  kExitFailed = 1,
  kExitBadInput = 2,
  kExitInternal = 3,
};

}  // namespace ftc::io
