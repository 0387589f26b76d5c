"""The recursive ray tracer (lecture pages 102–104): the scene file, the float64 CPU reference, the
GPU tracer, POV-Ray export and the raster view beside it."""
