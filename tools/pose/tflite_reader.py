"""A small reader for TFLite flatbuffer models (schema v3, identifier "TFL3").

Debian ships python3-flatbuffers but no bindings generated from the TFLite schema, so the
tables are walked with the generic `flatbuffers.table.Table` API. Only the fields the
BlazePose models need are read (field numbers from tensorflow/lite/schema/schema.fbs):

  Model:          1 operator_codes, 2 subgraphs, 4 buffers
  OperatorCode:   0 deprecated_builtin_code (int8), 3 builtin_code (int32); the code is the max
  SubGraph:       0 tensors, 1 inputs, 2 outputs, 3 operators
  Tensor:         0 shape, 1 type, 2 buffer, 3 name, 6 sparsity
  SparsityParameters: 0 traversal_order, 1 block_map, 2 dim_metadata
  DimensionMetadata:  0 format, 1 dense_size, 2/3 array_segments (union type/value),
                      4/5 array_indices (union type/value); union tables hold field 0 values
  Operator:       0 opcode_index, 1 inputs, 2 outputs, 4 builtin_options (table)
  Buffer:         0 data
  Options tables: see OPTION_FIELDS below.
"""
import flatbuffers
from flatbuffers import number_types as N
from flatbuffers.table import Table
import numpy as np

# BuiltinOperator codes used here (schema.fbs enum BuiltinOperator).
BUILTIN = {0: "ADD", 2: "CONCATENATION", 3: "CONV_2D", 4: "DEPTHWISE_CONV_2D",
           5: "DEPTH_TO_SPACE", 6: "DEQUANTIZE", 14: "LOGISTIC", 17: "MAX_POOL_2D",
           18: "MUL", 22: "RESHAPE", 23: "RESIZE_BILINEAR", 34: "PAD", 124: "DENSIFY"}
# TensorType enum -> numpy dtype.
TENSOR_TYPE = {0: np.float32, 1: np.float16, 2: np.int32, 3: np.uint8, 4: np.int64, 9: np.int8}
ACTIVATION = {0: None, 1: "RELU", 2: "RELU_N1_TO_1", 3: "RELU6", 4: "TANH"}
PADDING = {0: "SAME", 1: "VALID"}

# For each operator, its options' fields: (name, field number, flatbuffer type, default).
OPTION_FIELDS = {
    "CONV_2D": [("padding", 0, N.Int8Flags, 0), ("stride_w", 1, N.Int32Flags, 0),
                ("stride_h", 2, N.Int32Flags, 0), ("activation", 3, N.Int8Flags, 0),
                ("dilation_w", 4, N.Int32Flags, 1), ("dilation_h", 5, N.Int32Flags, 1)],
    "DEPTHWISE_CONV_2D": [("padding", 0, N.Int8Flags, 0), ("stride_w", 1, N.Int32Flags, 0),
                          ("stride_h", 2, N.Int32Flags, 0),
                          ("depth_multiplier", 3, N.Int32Flags, 0),
                          ("activation", 4, N.Int8Flags, 0), ("dilation_w", 5, N.Int32Flags, 1),
                          ("dilation_h", 6, N.Int32Flags, 1)],
    "MAX_POOL_2D": [("padding", 0, N.Int8Flags, 0), ("stride_w", 1, N.Int32Flags, 0),
                    ("stride_h", 2, N.Int32Flags, 0), ("filter_w", 3, N.Int32Flags, 0),
                    ("filter_h", 4, N.Int32Flags, 0), ("activation", 5, N.Int8Flags, 0)],
    "ADD": [("activation", 0, N.Int8Flags, 0)],
    "MUL": [("activation", 0, N.Int8Flags, 0)],
    "CONCATENATION": [("axis", 0, N.Int32Flags, 0), ("activation", 1, N.Int8Flags, 0)],
    "RESIZE_BILINEAR": [("align_corners", 2, N.BoolFlags, False),
                        ("half_pixel_centers", 3, N.BoolFlags, False)],
    "DEPTH_TO_SPACE": [("block_size", 0, N.Int32Flags, 0)],
}


def _field(t, i):
    return t.Offset(4 + 2 * i)


def _scalar(t, i, flags, default):
    o = _field(t, i)
    return t.Get(flags, t.Pos + o) if o else default


def _vector(t, i, dtype):
    o = _field(t, i)
    if not o:
        return np.zeros(0, dtype)
    start, n = t.Vector(o), t.VectorLen(o)
    return np.frombuffer(t.Bytes, dtype=dtype, count=n, offset=start).copy()


def _string(t, i):
    o = _field(t, i)
    return t.String(t.Pos + o).decode() if o else ""


def _table(t, i):
    o = _field(t, i)
    return Table(t.Bytes, t.Indirect(t.Pos + o)) if o else None


def _tables(t, i):
    o = _field(t, i)
    if not o:
        return []
    start, n = t.Vector(o), t.VectorLen(o)
    return [Table(t.Bytes, t.Indirect(start + 4 * k)) for k in range(n)]


class Tensor:
    def __init__(self, index, shape, dtype, name, data, sparsity):
        self.index, self.shape, self.dtype, self.name = index, shape, dtype, name
        self.data = data          # numpy array (constant) or None (activation)
        self.sparsity = sparsity  # dict or None


class Operator:
    def __init__(self, op, inputs, outputs, options):
        self.op, self.inputs, self.outputs, self.options = op, inputs, outputs, options


class Model:
    def __init__(self, tensors, operators, inputs, outputs):
        self.tensors, self.operators, self.inputs, self.outputs = tensors, operators, inputs, outputs


def _sparsity(t):
    sp = _table(t, 6)
    if sp is None:
        return None
    dims = []
    for d in _tables(sp, 2):
        dim = {"format": _scalar(d, 0, N.Int8Flags, 0), "dense_size": _scalar(d, 1, N.Int32Flags, 0)}
        for name, type_field, value_field in (("segments", 2, 3), ("indices", 4, 5)):
            kind = _scalar(d, type_field, N.Uint8Flags, 0)
            if kind:
                value = _table(d, value_field)
                dtype = {1: np.int32, 2: np.uint16, 3: np.uint8}[kind]
                dim[name] = _vector(value, 0, dtype).astype(np.int64)
        dims.append(dim)
    return {"traversal_order": _vector(sp, 0, np.int32), "block_map": _vector(sp, 1, np.int32),
            "dim_metadata": dims}


def read(path):
    buf = bytearray(open(path, "rb").read())
    if buf[4:8] != b"TFL3":
        raise ValueError(f"{path}: not a TFLite model (no TFL3 identifier)")
    root = Table(buf, flatbuffers.encode.Get(N.UOffsetTFlags.packer_type, buf, 0))
    codes = []
    for oc in _tables(root, 1):
        code = max(_scalar(oc, 0, N.Int8Flags, 0), _scalar(oc, 3, N.Int32Flags, 0))
        if code not in BUILTIN:
            raise ValueError(f"{path}: unsupported operator code {code}")
        codes.append(BUILTIN[code])
    buffers = [_vector(b, 0, np.uint8) for b in _tables(root, 4)]
    subgraphs = _tables(root, 2)
    if len(subgraphs) != 1:
        raise ValueError(f"{path}: expected one subgraph, found {len(subgraphs)}")
    sg = subgraphs[0]
    tensors = []
    for k, t in enumerate(_tables(sg, 0)):
        shape = [int(s) for s in _vector(t, 0, np.int32)]
        ttype = _scalar(t, 1, N.Int8Flags, 0)
        if ttype not in TENSOR_TYPE:
            raise ValueError(f"{path}: tensor {k} has unsupported type {ttype}")
        dtype = TENSOR_TYPE[ttype]
        raw = buffers[_scalar(t, 2, N.Uint32Flags, 0)]
        sparsity = _sparsity(t)
        data = None
        if raw.size:
            data = np.frombuffer(raw.tobytes(), dtype=dtype)
            if sparsity is None:
                data = data.reshape(shape)
        tensors.append(Tensor(k, shape, dtype, _string(t, 3), data, sparsity))
    operators = []
    for o in _tables(sg, 3):
        op = codes[_scalar(o, 0, N.Uint32Flags, 0)]
        options = {}
        opt = _table(o, 4)
        for name, field, flags, default in OPTION_FIELDS.get(op, []):
            options[name] = _scalar(opt, field, flags, default) if opt else default
        operators.append(Operator(op, [int(i) for i in _vector(o, 1, np.int32)],
                                  [int(i) for i in _vector(o, 2, np.int32)], options))
    return Model(tensors, operators, [int(i) for i in _vector(sg, 1, np.int32)],
                 [int(i) for i in _vector(sg, 2, np.int32)])


def densify(t):
    """Dense array of a sparse constant tensor (TFLite's DENSIFY of its CSR/dense format).

    Walks the dimensions in traversal order; DENSE dims enumerate 0..dense_size-1, SPARSE_CSR
    dims take the index list between segments[p] and segments[p+1] of the parent position.
    Block sparsity (block_map) is not used by these models and is rejected."""
    sp = t.sparsity
    if sp["block_map"].size:
        raise ValueError(f"tensor {t.name}: block-sparse weights are not supported")
    order = list(sp["traversal_order"])
    dense = np.zeros(t.shape, dtype=t.dtype)
    values = t.data
    coords = [()]  # list of partial index tuples in traversal order
    positions = [0]
    for dim_k, dim in zip(order, sp["dim_metadata"]):
        new_coords, new_positions = [], []
        if dim["format"] == 0:
            n = dim["dense_size"]
            for c, p in zip(coords, positions):
                for i in range(n):
                    new_coords.append(c + (i,))
                    new_positions.append(p * n + i)
        else:
            seg, idx = dim["segments"], dim["indices"]
            for c, p in zip(coords, positions):
                for q in range(seg[p], seg[p + 1]):
                    new_coords.append(c + (int(idx[q]),))
                    new_positions.append(q)
        coords, positions = new_coords, new_positions
    if len(coords) != values.size:
        raise ValueError(f"tensor {t.name}: {values.size} values for {len(coords)} positions")
    inv = np.argsort(order)
    for c, p in zip(coords, positions):
        dense[tuple(c[j] for j in inv)] = values[p]
    return dense
