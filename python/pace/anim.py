"""pace.anim: motion curves (Path, Curve, DistanceTiming) and TimeWarp, defined in the extension module.

`import pace` registers the extension's submodule as pace.anim itself; this file is what a
tool that reads the package's files (an editor, a linter) finds.
"""

from . import _pace

Path = _pace.anim.Path
Curve = _pace.anim.Curve
DistanceTiming = _pace.anim.DistanceTiming
TimeWarp = _pace.anim.TimeWarp
