"""The shape of a lecture program (`base.Scene`) and where it runs: headless (`offscreen`, `headless`)
or in a glfw window (`window`), with its overlays, labels and viewport grids."""
