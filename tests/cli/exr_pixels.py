"""An EXR's channels as lists of floats, by name, read through OpenImageIO's oiiotool (--info for the
channel names, --dumpdata for the values): what the command-line tests use to check pace's passes
without pace's own reader. Usage from another script: `from exr_pixels import read_channels`."""
import re
import subprocess


def read_channels(path):
    """(width, height, {channel name: [value per pixel, row-major]})."""
    info = subprocess.run(["oiiotool", "--info", "-v", path], check=True, capture_output=True, text=True).stdout
    size = re.search(r":\s+(\d+) x\s+(\d+),", info)
    width, height = int(size.group(1)), int(size.group(2))
    names = [re.sub(r" \(.*\)$", "", c.strip())
             for c in re.search(r"channel list: (.*)", info).group(1).split(", ")]
    dump = subprocess.run(["oiiotool", "--dumpdata:empty=1", path], check=True, capture_output=True,
                          text=True).stdout
    channels = {name: [] for name in names}
    for line in dump.splitlines():
        if not line.strip().startswith("Pixel ("):
            continue
        values = line.split(":", 1)[1].split()
        for name, value in zip(names, values):
            channels[name].append(float(value))
    assert all(len(v) == width * height for v in channels.values()), path
    return width, height, channels
