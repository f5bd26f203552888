# Test executables for anim/ (each block owned by one part of the work).
