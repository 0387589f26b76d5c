"""What the emulation is checked against: Mesa's own fixed-function pipeline through PyOpenGL
(`native`), the lighting equation in float64 (`lighting_model`), analytic ray-cast references
(`reference`) and the image metrics (`metrics`)."""
