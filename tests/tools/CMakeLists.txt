# Test executables for tools/ (each block owned by one part of the work).
