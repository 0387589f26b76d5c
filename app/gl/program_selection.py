"""The program cache stage: which compiled variant of shaders/fixed_function.glsl draws the current
state, found by the shader key's own inputs (app/gl/shader_key.py), so the lookup and the key can
never disagree. Per draw the work is one tuple of a few values and a dictionary lookup; the key and
its `#define`s are built once per new combination.

The lighting part of the inputs is kept per `Lighting.light_version` (app/gl/lighting.py says why
that is safe), since it sorts the enabled lights by kind."""

from __future__ import annotations

import moderngl

from app.gl.lighting import lighting_inputs
from app.gl.programs import ProgramCache
from app.gl.shader_key import DrawShape, ShaderKey, key_from_inputs, key_inputs

# Input combinations remembered before the table starts over (a program sweeping states endlessly).
REMEMBERED = 256


class ProgramSelection:
    def __init__(self, programs: ProgramCache) -> None:
        self.programs = programs
        self._by_inputs: dict[tuple, tuple[ShaderKey, moderngl.Program]] = {}
        self._lit = None  # the Lighting whose part below is kept, and its light_version then
        self._light_version = -1
        self._lighting_part: tuple | None = None
        self.keys_used: dict[ShaderKey, None] = {}  # in first-use order (`python -m app shader`)
        self.last: tuple[ShaderKey, moderngl.Program] | None = None  # what the latest draw used

    def select(self, state, shape: DrawShape) -> tuple[ShaderKey, moderngl.Program]:
        """(key, program) for drawing `shape` in `state`."""
        lit = state.lighting
        if lit.light_version != self._light_version or lit is not self._lit:
            self._lighting_part = lighting_inputs(state)
            self._lit, self._light_version = lit, lit.light_version
        inputs = key_inputs(state, shape, self._lighting_part)
        found = self._by_inputs.get(inputs)
        if found is None:
            if len(self._by_inputs) >= REMEMBERED:
                self._by_inputs.clear()
            key = key_from_inputs(inputs)
            found = self._by_inputs[inputs] = (key, self.programs.get(key.variant()))
        if found is not self.last:  # consecutive draws mostly share one: no key hashed for them
            self.keys_used[found[0]] = None
            self.last = found
        return found

    def forget_keys_used(self) -> None:
        self.keys_used.clear()
        self.last = None

    def release(self) -> None:
        self._by_inputs.clear()
        self.keys_used.clear()
        self.last = None
        self.programs.release()
