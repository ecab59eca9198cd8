#!/usr/bin/env python3
"""An independent NumPy implementation of the TFLite operator semantics the BlazePose models
use, run directly on the TFLite graph (NHWC, float64), and the reference data for the
converter test.

It shares nothing with tflite2onnx.py except the flatbuffer reader (tflite_reader.read):
the operators are evaluated here from the TFLite definitions (tensorflow/lite/kernels/
internal/reference/*.h): SAME padding with the extra pixel after, depthwise channels with
depth_multiplier 1, RESIZE_BILINEAR with half_pixel_centers (lower index clamped to 0, upper
to size-1), DEPTH_TO_SPACE in TF's (block_row, block_col, channel) order, DENSIFY from the
sparse CSR metadata, DEQUANTIZE fp16 -> float.

usage: tflite_ref.py MODEL.tflite OUT_DIR NAME   -> OUT_DIR/NAME.json + raw float32 files
The input is fixed: a smooth random image (numpy PCG64, seed 20180305) plus pixel noise,
in [0, 1] for landmark models and [-1, 1] for the detector (the models' input ranges).
"""
import json
import math
import os
import sys

import numpy as np

import tflite_reader


def same_or_valid(padding, size, k, s, d):
    k_eff = (k - 1) * d + 1
    if padding == 0:  # SAME
        out = (size + s - 1) // s
        total = max((out - 1) * s + k_eff - size, 0)
        return out, total // 2, total - total // 2
    return (size - k_eff) // s + 1, 0, 0


def fused(x, act):
    if act in (None, 0):
        return x
    if act == 1:
        return np.maximum(x, 0)
    if act == 3:
        return np.clip(x, 0, 6)
    raise ValueError(f"activation {act}")


def conv(x, w, b, o, depthwise):
    n, h, wd, c = x.shape
    kh, kw = w.shape[1], w.shape[2]
    sh, sw, dh, dw = o["stride_h"], o["stride_w"], o["dilation_h"], o["dilation_w"]
    oh, pt, pb = same_or_valid(o["padding"], h, kh, sh, dh)
    ow, pl, pr = same_or_valid(o["padding"], wd, kw, sw, dw)
    xp = np.pad(x, ((0, 0), (pt, pb), (pl, pr), (0, 0)))
    out = np.zeros((n, oh, ow, w.shape[0] if not depthwise else w.shape[3]))
    if depthwise and o["depth_multiplier"] != 1 and w.shape[3] != c:
        raise ValueError("depth_multiplier != 1 is not used by these models")
    for i in range(kh):
        for j in range(kw):
            patch = xp[:, i * dh: i * dh + sh * (oh - 1) + 1: sh, j * dw: j * dw + sw * (ow - 1) + 1: sw, :]
            if depthwise:
                out += patch * w[0, i, j, :]
            else:
                out += patch @ w[:, i, j, :].T
    if b is not None:
        out += b
    return out


def max_pool(x, o):
    n, h, wd, c = x.shape
    kh, kw, sh, sw = o["filter_h"], o["filter_w"], o["stride_h"], o["stride_w"]
    oh, pt, pb = same_or_valid(o["padding"], h, kh, sh, 1)
    ow, pl, pr = same_or_valid(o["padding"], wd, kw, sw, 1)
    xp = np.pad(x, ((0, 0), (pt, pb), (pl, pr), (0, 0)), constant_values=-np.inf)
    out = np.full((n, oh, ow, c), -np.inf)
    for i in range(kh):
        for j in range(kw):
            out = np.maximum(out, xp[:, i: i + sh * (oh - 1) + 1: sh, j: j + sw * (ow - 1) + 1: sw, :])
    return out


def resize_bilinear_half_pixel(x, new_h, new_w):
    n, h, w, c = x.shape

    def axis(out_size, in_size):
        scale = in_size / out_size
        v = (np.arange(out_size) + 0.5) * scale - 0.5
        lo = np.maximum(np.floor(v), 0).astype(int)
        hi = np.minimum(np.ceil(v), in_size - 1).astype(int)
        return lo, hi, v - lo

    y0, y1, dy = axis(new_h, h)
    x0, x1, dx = axis(new_w, w)
    dy = dy[None, :, None, None]
    dx = dx[None, None, :, None]
    top = x[:, y0][:, :, x0] * (1 - dx) + x[:, y0][:, :, x1] * dx
    bottom = x[:, y1][:, :, x0] * (1 - dx) + x[:, y1][:, :, x1] * dx
    return top * (1 - dy) + bottom * dy


def depth_to_space(x, bs):
    n, h, w, c = x.shape
    cout = c // (bs * bs)
    return x.reshape(n, h, w, bs, bs, cout).transpose(0, 1, 3, 2, 4, 5).reshape(n, h * bs, w * bs, cout)


def densify_csr(t):
    """Expands a TFLite sparse tensor: walk the traversal order recursively; a dense level
    multiplies the parent position by its size, a CSR level indexes its segments."""
    sp = t.sparsity
    order = [int(k) for k in sp["traversal_order"]]
    dims = sp["dim_metadata"]
    dense = np.zeros(t.shape, np.float64)
    values = t.data.astype(np.float64)

    def walk(level, parent, index):
        if level == len(order):
            full = [0] * len(order)
            for lvl, axis in enumerate(order):
                full[axis] = index[lvl]
            dense[tuple(full)] = values[parent]
            return
        d = dims[level]
        if d["format"] == 0:
            for i in range(d["dense_size"]):
                walk(level + 1, parent * d["dense_size"] + i, index + [i])
        else:
            for q in range(int(d["segments"][parent]), int(d["segments"][parent + 1])):
                walk(level + 1, q, index + [int(d["indices"][q])])

    walk(0, 0, [])
    return dense


def run(model, x):
    """Evaluates the graph on input x (NHWC); returns {output name: array}."""
    val = {model.inputs[0]: x.astype(np.float64)}

    def get(i):
        if i in val:
            return val[i]
        t = model.tensors[i]
        if t.data is None or t.sparsity is not None:
            raise ValueError(f"tensor {t.name} has no value")
        return t.data.astype(np.float64) if t.dtype != np.float16 else t.data

    for op in model.operators:
        o, ins, out = op.options, op.inputs, op.outputs[0]
        if op.op == "DENSIFY":
            r = densify_csr(model.tensors[ins[0]])
        elif op.op == "DEQUANTIZE":
            r = get(ins[0]).astype(np.float64)
        elif op.op in ("CONV_2D", "DEPTHWISE_CONV_2D"):
            b = get(ins[2]) if len(ins) > 2 and ins[2] >= 0 else None
            r = fused(conv(get(ins[0]), get(ins[1]), b, o, op.op == "DEPTHWISE_CONV_2D"), o["activation"])
        elif op.op == "ADD":
            r = fused(get(ins[0]) + get(ins[1]), o["activation"])
        elif op.op == "MUL":
            r = fused(get(ins[0]) * get(ins[1]), o["activation"])
        elif op.op == "MAX_POOL_2D":
            r = fused(max_pool(get(ins[0]), o), o["activation"])
        elif op.op == "PAD":
            r = np.pad(get(ins[0]), [tuple(p) for p in get(ins[1]).astype(int).reshape(-1, 2)])
        elif op.op == "RESHAPE":
            r = get(ins[0]).reshape(model.tensors[out].shape)
        elif op.op == "RESIZE_BILINEAR":
            size = get(ins[1]).astype(int)
            r = resize_bilinear_half_pixel(get(ins[0]), size[0], size[1])
        elif op.op == "CONCATENATION":
            r = fused(np.concatenate([get(i) for i in ins], axis=o["axis"]), o["activation"])
        elif op.op == "DEPTH_TO_SPACE":
            r = depth_to_space(get(ins[0]), o["block_size"])
        elif op.op == "LOGISTIC":
            r = 1.0 / (1.0 + np.exp(-get(ins[0])))
        else:
            raise ValueError(f"operator {op.op} not implemented")
        if list(r.shape) != list(model.tensors[out].shape):
            raise ValueError(f"{op.op}: shape {r.shape} != {model.tensors[out].shape}")
        val[out] = r
    return {model.tensors[i].name: val[i] for i in model.outputs}


def fixed_input(shape, lo, hi, seed=20180305):
    rng = np.random.Generator(np.random.PCG64(seed))
    n, h, w, c = shape
    coarse = rng.uniform(0, 1, (n, 9, 9, c))
    smooth = resize_bilinear_half_pixel(coarse, h, w)
    img = np.clip(smooth + rng.normal(0, 0.05, shape), 0, 1)
    return (lo + (hi - lo) * img).astype(np.float32)


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    path, out_dir, name = argv
    model = tflite_reader.read(path)
    shape = model.tensors[model.inputs[0]].shape
    lo = -1.0 if shape[1] == 224 else 0.0
    x = fixed_input(shape, lo, 1.0)
    outs = run(model, x)
    os.makedirs(out_dir, exist_ok=True)
    meta = {"model": os.path.basename(path), "input": {"file": f"{name}.input.f32", "shape_nhwc": shape,
                                                       "range": [lo, 1.0]}, "outputs": []}
    x.astype("<f4").tofile(os.path.join(out_dir, f"{name}.input.f32"))
    for k, v in outs.items():
        f = f"{name}.{k}.f32"
        v.astype("<f4").tofile(os.path.join(out_dir, f))
        meta["outputs"].append({"name": k, "file": f, "shape": list(v.shape)})
    tmp = os.path.join(out_dir, f"{name}.json.tmp")
    with open(tmp, "w") as fh:
        json.dump(meta, fh, indent=1)
    os.replace(tmp, os.path.join(out_dir, f"{name}.json"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
