"""Where the add-on finds `import pace`.

First the copy the build put inside the add-on's zip (pace_timing/pace/, the module built with
this add-on, so the two always match); else a `pace` on Blender's sys.path, such as
`cmake --install build --prefix /usr/local`'s (/usr/local/lib/python3/dist-packages, put on
sys.path by the pace.pth it installs beside Python 3.11's site directory). docs/blender.md says both.
"""

_module = None
_error = None


def pace():
    """The pace module; raises ImportError naming both places when neither holds it."""
    global _module, _error
    if _module is not None:
        return _module
    if _error is not None:
        raise ImportError(_error)
    try:
        from . import pace as bundled  # the zip's copy

        _module = bundled
    except ImportError as bundled_error:
        try:
            import pace as installed  # the install prefix's (pace.pth)

            _module = installed
        except ImportError as installed_error:
            _error = (
                "pace timing: the pace Python module is neither inside the add-on (%s) nor on sys.path (%s); "
                "install the add-on from build/blender/pace_timing.zip or run cmake --install build --prefix "
                "/usr/local (docs/blender.md)" % (bundled_error, installed_error)
            )
            raise ImportError(_error) from installed_error
    return _module
