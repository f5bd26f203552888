# shellcheck shell=sh
# Meshes the benchmark scripts generate, shared so that every script traces the same triangles.
# POSIX sh, sourced: `. bench/bench_meshes.sh`, then `write_uv_sphere FILE` or
# `write_terrain FILE GRID`.

# UV sphere of radius 1: 200 slices x 201 stacks, triangle fans at the poles, quads between:
# 2 * 200 + 2 * 200 * 199 = 80,000 triangles, with normals.
write_uv_sphere() {
  awk -v slices=200 -v stacks=201 'BEGIN {
    pi = 3.14159265358979
    print "v 0 1 0"; print "vn 0 1 0"
    for (j = 1; j < stacks; j++) { th = pi * j / stacks
      for (i = 0; i < slices; i++) { ph = 2 * pi * i / slices
        x = sin(th) * cos(ph); y = cos(th); z = sin(th) * sin(ph)
        printf "v %.6f %.6f %.6f\nvn %.6f %.6f %.6f\n", x, y, z, x, y, z } }
    print "v 0 -1 0"; print "vn 0 -1 0"
    bottom = 2 + (stacks - 1) * slices
    for (i = 0; i < slices; i++) { a = 2 + i; b = 2 + (i + 1) % slices; printf "f 1//1 %d//%d %d//%d\n", b, b, a, a }
    for (j = 0; j < stacks - 2; j++) for (i = 0; i < slices; i++) {
      a = 2 + j * slices + i; b = 2 + j * slices + (i + 1) % slices; c = a + slices; d = b + slices
      printf "f %d//%d %d//%d %d//%d\nf %d//%d %d//%d %d//%d\n", a, a, b, b, c, c, b, b, d, d, c, c }
    for (i = 0; i < slices; i++) { a = 2 + (stacks - 2) * slices + i; b = 2 + (stacks - 2) * slices + (i + 1) % slices
      printf "f %d//%d %d//%d %d//%d\n", bottom, bottom, a, a, b, b }
  }' > "$1"
}

# Height field y = 0.15 sin(5x) cos(4z) + 0.05 sin(17x + 9z) over [-2, 2]^2 (GRID x GRID quads),
# with normals.
write_terrain() {
  awk -v n="$2" 'BEGIN {
    for (j = 0; j <= n; j++) for (i = 0; i <= n; i++) {
      x = -2 + 4 * i / n; z = -2 + 4 * j / n
      y = 0.15 * sin(5 * x) * cos(4 * z) + 0.05 * sin(17 * x + 9 * z)
      dx = 0.75 * cos(5 * x) * cos(4 * z) + 0.85 * cos(17 * x + 9 * z)
      dz = -0.6 * sin(5 * x) * sin(4 * z) + 0.45 * cos(17 * x + 9 * z)
      printf "v %.6f %.6f %.6f\n", x, y, z
      l = sqrt(dx * dx + 1 + dz * dz); printf "vn %.6f %.6f %.6f\n", -dx / l, 1 / l, -dz / l
    }
    for (j = 0; j < n; j++) for (i = 0; i < n; i++) {
      a = j * (n + 1) + i + 1; b = a + 1; c = a + n + 1; d = c + 1
      printf "f %d//%d %d//%d %d//%d\nf %d//%d %d//%d %d//%d\n", a, a, c, c, b, b, b, b, c, c, d, d
    }
  }' > "$1"
}
