# Google Benchmark programs; speed targets are checked here, never in timed tests.
