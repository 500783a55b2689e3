"""A small ONNX interpreter in NumPy for the op subset of mpyr's exports, written for the export
check (export_formats_check.py) from the ONNX operator specification, independent of the C++
exporter. Python's onnx 1.12 (Debian 12) has no onnx.reference and onnxruntime is not packaged.

Every op computes in the dtype of its inputs (float32 for the networks), as a runtime would.
Unknown ops, attributes this subset ignores, and undefined inputs raise.
"""

import numpy as np
from onnx import helper, numpy_helper

TENSOR_TYPES = {1: np.float32, 6: np.int32, 7: np.int64, 9: np.bool_, 11: np.float64}


def _attributes(node):
    return {a.name: helper.get_attribute_value(a) for a in node.attribute}


def _gemm(inputs, alpha=1.0, beta=1.0, transA=0, transB=0):
    a, b = inputs[0], inputs[1]
    a = a.T if transA else a
    b = b.T if transB else b
    y = np.asarray(alpha, a.dtype) * (a @ b)
    if len(inputs) > 2 and inputs[2] is not None:
        y = y + np.asarray(beta, a.dtype) * inputs[2]
    return y


def _clip(inputs):
    x = inputs[0]
    low = inputs[1] if len(inputs) > 1 and inputs[1] is not None else None
    high = inputs[2] if len(inputs) > 2 and inputs[2] is not None else None
    if low is not None:
        x = np.maximum(x, low)
    if high is not None:
        x = np.minimum(x, high)
    return x


def _slice(inputs):
    data, starts, ends = inputs[0], inputs[1], inputs[2]
    axes = inputs[3] if len(inputs) > 3 and inputs[3] is not None else range(len(starts))
    steps = inputs[4] if len(inputs) > 4 and inputs[4] is not None else [1] * len(starts)
    index = [slice(None)] * data.ndim
    for start, end, axis, step in zip(starts, ends, axes, steps):
        index[int(axis)] = slice(int(start), int(end), int(step))
    return data[tuple(index)]


def _sigmoid(x):
    with np.errstate(over="ignore"):
        return (np.ones((), x.dtype) / (np.ones((), x.dtype) + np.exp(-x))).astype(x.dtype)


def _elu(x, alpha=1.0):
    with np.errstate(over="ignore"):
        return np.where(x > 0, x, np.asarray(alpha, x.dtype) * np.expm1(np.minimum(x, 0)))


OPS = {
    "Add": lambda i, a: i[0] + i[1],
    "Mul": lambda i, a: i[0] * i[1],
    "Sub": lambda i, a: i[0] - i[1],
    "Div": lambda i, a: i[0] / i[1],
    "Identity": lambda i, a: i[0],
    "Relu": lambda i, a: np.maximum(i[0], np.zeros((), i[0].dtype)),
    "Tanh": lambda i, a: np.tanh(i[0]),
    "Sigmoid": lambda i, a: _sigmoid(i[0]),
    "Elu": lambda i, a: _elu(i[0], **a),
    "Gemm": lambda i, a: _gemm(i, **a),
    "MatMul": lambda i, a: i[0] @ i[1],
    "Clip": lambda i, a: _clip(i),
    "Concat": lambda i, a: np.concatenate(i, axis=a["axis"]),
    "Slice": lambda i, a: _slice(i),
    "Unsqueeze": lambda i, a: np.expand_dims(i[0], tuple(int(x) for x in i[1])),
    "Equal": lambda i, a: np.equal(i[0], i[1]),
    "Cast": lambda i, a: i[0].astype(TENSOR_TYPES[a["to"]]),
}

ALLOWED_ATTRIBUTES = {"Elu": {"alpha"}, "Gemm": {"alpha", "beta", "transA", "transB"},
                      "Concat": {"axis"}, "Cast": {"to"}}


def run(model, feeds):
    """Evaluates model.graph on feeds (name -> array); returns {output name: array}."""
    values = {t.name: numpy_helper.to_array(t) for t in model.graph.initializer}
    values.update(feeds)
    for node in model.graph.node:
        if node.op_type not in OPS:
            raise NotImplementedError("op %s (node %s)" % (node.op_type, node.name))
        attributes = _attributes(node)
        unknown = set(attributes) - ALLOWED_ATTRIBUTES.get(node.op_type, set())
        if unknown:
            raise NotImplementedError("%s attributes %s" % (node.op_type, sorted(unknown)))
        inputs = []
        for name in node.input:
            if name and name not in values:
                raise KeyError("node %s reads %s before it is defined" % (node.name, name))
            inputs.append(values[name] if name else None)
        if len(node.output) != 1:
            raise NotImplementedError("%s with %d outputs" % (node.op_type, len(node.output)))
        values[node.output[0]] = np.asarray(OPS[node.op_type](inputs, attributes))
    return {o.name: values[o.name] for o in model.graph.output}
