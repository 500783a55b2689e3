"""The export-format check (CTest pyramid_export_formats_*): `mpyr export pyramid --format
torch,onnx` of a pyramid, then every network loaded back by the reader it is meant for and run on
the reference batch the C++ code wrote (reference.npz: random raw inputs and our outputs):
  torch  the export's own pyramid_torch.py modules over state dicts read by
         torch.load(weights_only=True); state dict keys equal the module's
  onnx   onnx.checker.check_model(full_check=True) (with strict shape inference), opset 13,
         named inputs and outputs with their dtypes and a dynamic batch, then onnx_numpy.py's
         interpreter on the whole batch and on its first rows alone; initializers equal the
         state dict's tensors of the same name
Each output matches ours to --tolerance in max-norm relative error, max|ours - theirs| / max|ours|.
Exits 77 (CTest's SKIP_RETURN_CODE) when NumPy, PyTorch or ONNX is missing, 1 on a mismatch.

usage: export_formats_check.py --mpyr MPYR --work DIR (--pyramid DIR|FILE | --make-pyramid WRITER)
"""

import argparse
import json
import os
import shutil
import subprocess
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree or the export
SKIP = 77


def import_readers():
    try:
        import numpy  # noqa: F401
        import onnx  # noqa: F401
        import onnx.checker  # noqa: F401
        import onnx.numpy_helper  # noqa: F401
        import torch  # noqa: F401
    except ImportError as error:
        print("SKIP: %s (needs python3-numpy, python3-torch and python3-onnx)" % error)
        sys.exit(SKIP)


def relative_error(ours, theirs):
    import numpy as np
    ours = np.asarray(ours, dtype=np.float64)
    theirs = np.asarray(theirs, dtype=np.float64)
    if ours.shape != theirs.shape:
        raise AssertionError("shape %s, ours %s" % (theirs.shape, ours.shape))
    scale = np.abs(ours).max()
    return float(np.abs(ours - theirs).max() / scale) if scale > 0 else float(np.abs(theirs).max())


def export(mpyr, pyramid, out, seed):
    shutil.rmtree(out, ignore_errors=True)
    command = [mpyr, "export", "pyramid", "--pyramid", pyramid, "--format", "torch,onnx",
               "--out", out, "--reference-rows", "48", "--seed", str(seed)]
    print(" ".join(command), flush=True)
    subprocess.run(command, check=True)
    with open(os.path.join(out, "manifest.json"), encoding="utf-8") as f:
        return json.load(f)


def check_reference_covers_the_clip(name, config, state, reference, failures):
    """Some of the reference inputs must reach the normaliser's clip, or it goes untested."""
    import numpy as np
    if config["kind"] == "encoder":
        x = np.concatenate([reference[name + ".proprio"], reference[name + ".goal"]], axis=1)
    else:
        x = reference[name + ".proprio"]
    normalized = x * state["normalizer.scale"].numpy() + state["normalizer.shift"].numpy()
    if not (np.abs(normalized) > config["obs_clip"]).any():
        failures.append("%s: no reference input reaches the clip at %g"
                        % (name, config["obs_clip"]))


def check_torch(directory, name, config, reference, failures):
    import torch
    sys.path.insert(0, directory)
    try:
        import pyramid_torch
    finally:
        sys.path.pop(0)
    state = torch.load(os.path.join(directory, config["files"]["torch"]), weights_only=True)
    if not all(isinstance(v, torch.Tensor) and v.dtype == torch.float32 for v in state.values()):
        failures.append("%s.pt: not a state dict of float32 tensors" % name)
    module = pyramid_torch.load_network(directory, name)
    if list(module.state_dict().keys()) != list(state.keys()):
        failures.append("%s.pt: keys %s, module %s"
                        % (name, list(state), list(module.state_dict())))
    inputs = [torch.from_numpy(reference[name + "." + port["name"]]) for port in config["inputs"]]
    with torch.no_grad():
        outputs = module(*inputs)
    outputs = outputs if isinstance(outputs, tuple) else (outputs,)
    errors = {}
    for port, value in zip(config["outputs"], outputs):
        errors[port["name"]] = relative_error(reference[name + "." + port["name"]], value.numpy())
    return state, errors


def check_onnx(directory, name, config, reference, state, failures):
    import numpy as np
    import onnx
    from onnx import numpy_helper
    import onnx_numpy
    model = onnx.load(os.path.join(directory, config["files"]["onnx"]))
    onnx.checker.check_model(model, full_check=True)
    opsets = {o.domain: o.version for o in model.opset_import}
    if opsets != {"": 13}:
        failures.append("%s.onnx: opsets %s, expected the default domain at 13" % (name, opsets))
    dtypes = {"float32": onnx.TensorProto.FLOAT, "int64": onnx.TensorProto.INT64}
    for declared, ports in ((model.graph.input, config["inputs"]),
                            (model.graph.output, config["outputs"])):
        found = [(v.name, v.type.tensor_type.elem_type,
                  [d.dim_param or d.dim_value for d in v.type.tensor_type.shape.dim])
                 for v in declared]
        expected = [(p["name"], dtypes[p["dtype"]], p["shape"]) for p in ports]
        if found != expected:
            failures.append("%s.onnx: values %s, manifest %s" % (name, found, expected))
    initializers = {t.name: numpy_helper.to_array(t) for t in model.graph.initializer}
    for key, tensor in state.items():
        if key not in initializers or not np.array_equal(initializers[key], tensor.numpy()):
            failures.append("%s.onnx: initializer %s differs from the state dict's" % (name, key))
    errors = {}
    for rows in (None, 5):  # the whole batch, then another batch size through the same graph
        feeds = {p["name"]: reference[name + "." + p["name"]][:rows] for p in config["inputs"]}
        outputs = onnx_numpy.run(model, feeds)
        for port in config["outputs"]:
            ours = reference[name + "." + port["name"]][:rows]
            error = relative_error(ours, outputs[port["name"]])
            errors[port["name"]] = max(errors.get(port["name"], 0.0), error)
    return errors


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--mpyr", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--pyramid")
    parser.add_argument("--make-pyramid", help="a writer of a seeded pyramid checkpoint")
    parser.add_argument("--tolerance", type=float, default=1e-5)
    parser.add_argument("--seed", type=int, default=7, help="of the reference inputs")
    args = parser.parse_args()
    import_readers()
    import numpy as np

    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # onnx_numpy
    os.makedirs(args.work, exist_ok=True)
    pyramid = args.pyramid
    if args.make_pyramid:
        pyramid = os.path.join(args.work, "seeded.ckpt")
        subprocess.run([args.make_pyramid, pyramid], check=True)
    directory = os.path.join(args.work, "export")
    manifest = export(args.mpyr, pyramid, directory, args.seed)
    reference = dict(np.load(os.path.join(directory, "reference.npz")))

    failures = []
    worst = 0.0
    print("%-16s %-13s %12s %12s" % ("network", "output", "torch", "onnx"))
    for name, config in manifest["networks"].items():
        state, torch_errors = check_torch(directory, name, config, reference, failures)
        onnx_errors = check_onnx(directory, name, config, reference, state, failures)
        check_reference_covers_the_clip(name, config, state, reference, failures)
        for port in config["outputs"]:
            t, o = torch_errors[port["name"]], onnx_errors[port["name"]]
            print("%-16s %-13s %12.2e %12.2e" % (name, port["name"], t, o))
            worst = max(worst, t, o)
            for reader, error in (("torch", t), ("onnx", o)):
                if not error <= args.tolerance:
                    failures.append("%s %s (%s): relative error %.3g above %.3g"
                                    % (name, port["name"], reader, error, args.tolerance))
    print("networks: %d, largest relative error %.3g (tolerance %.3g)"
          % (len(manifest["networks"]), worst, args.tolerance))
    for failure in failures:
        print("FAIL:", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
