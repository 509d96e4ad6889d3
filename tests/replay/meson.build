# tests of mrt-replay (filled in below)
