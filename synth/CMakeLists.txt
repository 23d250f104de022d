# synth/: the synthesis side. Layers, bottom to top (no arrow runs back up):
#   lti/  state space, interconnection, frequency response, exact norms, Lyapunov,
#         pole placement, step response, margins
#   io/   user-input errors with file and line, YAML/JSON loaders, JSON writer
#   cli/  the ftcsynth command: argument parsing only, calls the libraries
add_subdirectory(lti)
add_subdirectory(io)
add_subdirectory(goals)
add_subdirectory(cli)
