# Test executables for renderer/ (each block owned by one part of the work).
