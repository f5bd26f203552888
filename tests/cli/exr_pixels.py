"""An EXR's channels by name, read through OpenImageIO's Python module (Debian's
python3-openimageio, for the system python3): what the command-line tests use to check pace's
passes without pace's own reader. Every value exactly, Cryptomatte's IDs being arbitrary float bits.
Usage: `from exr_pixels import read_channels` (run with /usr/bin/python3)."""
import OpenImageIO as oiio


def read_channels(path):
    """(width, height, {channel name: [value per pixel, row-major]})."""
    image = oiio.ImageInput.open(path)
    if image is None:
        raise RuntimeError(f"{path}: {oiio.geterror()}")
    spec = image.spec()
    pixels = image.read_image(0, 0, 0, spec.nchannels, "float")
    image.close()
    flat = pixels.reshape(spec.width * spec.height, spec.nchannels)
    channels = {name: flat[:, c].tolist() for c, name in enumerate(spec.channelnames)}
    return spec.width, spec.height, channels
