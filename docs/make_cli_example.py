"""Draw docs/cli_example.png from the command the README shows:
python docs/make_cli_example.py (runs ``nt-param nefertiti -o OUT --shift 5
--render`` in a temporary folder and puts its two pictures side by side)."""

import tempfile
from pathlib import Path

from PIL import Image

from nt_toolbox.cli import main

with tempfile.TemporaryDirectory() as out:
    code = main(["nefertiti", "-o", out, "--shift", "5", "--render", "-q"])
    if code:
        raise SystemExit(f"nt-param failed with status {code}")
    panels = [Image.open(Path(out) / f"nefertiti_{kind}.png").convert("RGB")
              .resize((360, 360), Image.LANCZOS) for kind in ("uv", "render")]
picture = Image.new("RGB", (730, 360), "white")
picture.paste(panels[0], (0, 0))
picture.paste(panels[1], (370, 0))
# 256 colours: a third of the size of full RGB, no visible difference at 360 px
picture.quantize(256, dither=Image.Dither.NONE).save(
    Path(__file__).with_name("cli_example.png"), optimize=True)
