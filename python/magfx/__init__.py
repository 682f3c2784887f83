"""magfx: the bit-exact fixed-point models of the magnetometer heading pipeline on numpy arrays.

    import magfx
    spec = magfx.load_spec("default-16")
    pipe = magfx.Pipeline(spec)                      # default constants, or Pipeline(spec, k)
    out = pipe.run({"mag_x": mx, "mag_y": my, "mag_z": mz, "pitch": p, "roll": r})
    out["heading"]                                   # uint64 binary angles, one per sample

Raw integers everywhere (the columns of docs/vectors.md); docs/python.md is the guide. The
calls are plain functions on arrays, so a cocotb coroutine can call them as they are.
"""
from ._magfx import (  # noqa: F401  (the extension's names are the API)
    Block,
    Constants,
    CordicAtan2,
    CordicRotate,
    Manifest,
    QFormat,
    Spec,
    SpecError,
    budget,
    constants_from_files,
    cross_check,
    default_constants,
    dequantise,
    load_spec,
    matvec,
    parse_spec,
    quantise,
    read_calibration,
    read_manifest,
    read_vectors,
    shipped_spec_names,
)


class Pipeline(Block):
    """The whole bit-exact pipeline of a spec (run() goes through run_batch).

    `spec` is a Spec or a spec name/file; `constants` defaults to default_constants(spec).
    run(arrays) takes a dict of the input columns (extra keys, such as the outputs of a
    read_vectors dict, are ignored) and returns a dict of every stage output."""

    def __init__(self, spec, constants=None):
        if not isinstance(spec, Spec):
            spec = load_spec(spec)
        super().__init__("pipeline", spec, default_constants(spec) if constants is None else constants)


def heading_degrees(raw, bits):
    """Binary angles of `bits` bits (numpy array) in degrees, [0, 360)."""
    return raw * (360.0 / float(1 << bits))


def recompute(folder):
    """(vectors, model outputs) of a vector folder: its columns as read_vectors gives them and
    every output of the folder's block recomputed from its inputs, spec and constants."""
    vectors = read_vectors(folder)
    m = read_manifest(folder)
    block = Block(m.block, m.spec, m.constants, m.exhaustive_bits)
    return vectors, block.run(vectors)
