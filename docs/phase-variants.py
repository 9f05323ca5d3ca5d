#!/usr/bin/env python3
"""Writes shader variants of a generated WGSL file with one rendering phase removed, so that
benchmarking them side by side (sdfc bench --shader) shows where a frame's time goes.

Usage: python3 docs/phase-variants.py SHADER.wgsl OUTDIR
Writes OUTDIR/NAME.full.wgsl and one OUTDIR/NAME.no_PHASE.wgsl per phase that the shader has:
  no_shadow   light without shadow rays
  no_sky      a constant background instead of the sky's noise
  no_texture  the default material instead of the scene's materials and textures
  no_light    the normal, materials and lights skipped: march, then a grey by distance
The variants keep the host interface, so the same runner and uniforms drive them.
"""
import pathlib
import re
import sys


def variants(src: str) -> dict[str, str]:
    out = {"full": src}
    no_shadow = re.sub(r"^\s*c\d+ = c\d+ \* shadow_\w+\(.*\);\n", "", src, flags=re.M)
    if no_shadow != src:
        out["no_shadow"] = no_shadow
    no_sky = src.replace("return sky(rd);", "return vec3<f32>(0.55, 0.65, 0.8);")
    if no_sky != src:
        out["no_sky"] = no_sky
    if "fn material_default(" in src and re.search(r"fn material_(?!default)\w+\(", src):
        out["no_texture"] = src.replace(
            "let s = sample_scene(p);", "let s = material_default(p, 0.0);"
        )
    marker = "    let n = scene_normal(p);\n"
    if marker in src:
        head, tail = src.split(marker, 1)
        # Drop the rest of shade_pixel's body up to its closing brace.
        end = tail.index("\n}\n")
        out["no_light"] = (
            head
            + "    return vec4<f32>(vec3<f32>(clamp(hit.x * 0.05, 0.0, 1.0)), 1.0);"
            + tail[end:]
        )
    return out


def main() -> None:
    shader, outdir = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    outdir.mkdir(parents=True, exist_ok=True)
    for name, text in variants(shader.read_text()).items():
        (outdir / f"{shader.stem}.{name}.wgsl").write_text(text)


if __name__ == "__main__":
    main()
