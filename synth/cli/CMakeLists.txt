# ftcsynth command
