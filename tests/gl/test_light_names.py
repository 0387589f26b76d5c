"""One `Light` (app/models/lights.py) across the emulation's light state, the lighting model and
the scenes; one `MaterialState` for GL's per-face material state (app/models/materials.py)."""

from __future__ import annotations

import app
from app.models.lights import Light
from app.models.materials import MaterialState
from app.oracle.lighting_model import apply_light, gl_default_material


def test_the_gl_light_state_holds_the_lighting_models_lights():
    light = Light(
        ambient=(0.1, 0.2, 0.3, 1.0),
        diffuse=(0.5, 0.5, 0.25, 1.0),
        specular=(1.0, 0.0, 0.5, 1.0),
        position=(1.0, 2.0, 3.0, 1.0),
        spot_direction=(0.0, -1.0, 0.0),
        spot_exponent=4.0,
        spot_cutoff=45.0,
        attenuation=(1.0, 0.5, 0.25),
    )
    with app.headless((8, 8)) as gl:
        lights = gl.state.lighting.lights
        assert lights == [Light.gl_default(i) for i in range(8)]
        apply_light(gl, 2, light)  # the identity modelview: eye coordinates as given
        assert lights[2] == light
        assert (lights[2].positional, lights[2].spot, lights[2].attenuated) == (True, True, True)
        assert gl.glGetError() == 0


def test_gls_initial_material_is_the_lighting_models():
    with app.headless((8, 8)) as gl:
        assert gl.state.lighting.front == gl.state.lighting.back == gl_default_material() == MaterialState()
        assert gl.glGetError() == 0
