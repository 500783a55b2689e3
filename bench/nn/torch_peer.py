#!/usr/bin/python3
"""PyTorch peer for the nn benchmarks: times the same MLP shapes on the CPU.

Run with Debian's /usr/bin/python3 (python3-torch). Serve mode (the default) reads one JSON case
per line on stdin and answers one JSON line on stdout, so `mpyr bench nn` can interleave our
runs with PyTorch's in one process pair; --case runs one case from the command line.
"""
import argparse
import ctypes
import json
import sys
import time

import torch


def blas_library():
    """Path of the BLAS torch's GEMMs resolve to (Debian links torch against libblas.so.3)."""
    with open("/proc/self/maps") as maps:
        for line in maps:
            if "libblas" in line or "openblas" in line or "blis" in line:
                return line.split()[-1]
    return "unknown"


def set_threads(threads):
    torch.set_num_threads(threads)
    # OpenBLAS's pthread pool ignores torch.set_num_threads; without this a "1 thread" run
    # would use every core inside GEMM.
    try:
        blas = ctypes.CDLL(blas_library())
        if hasattr(blas, "openblas_set_num_threads"):
            blas.openblas_set_num_threads(threads)
        elif hasattr(blas, "bli_thread_set_num_threads"):
            blas.bli_thread_set_num_threads(ctypes.c_long(threads))
    except OSError:
        pass


def build(sizes, activation):
    layers = []
    for i in range(len(sizes) - 1):
        layers.append(torch.nn.Linear(sizes[i], sizes[i + 1]))
        if i + 2 < len(sizes):
            layers.append({"silu": torch.nn.SiLU, "relu": torch.nn.ReLU, "elu": torch.nn.ELU,
                           "tanh": torch.nn.Tanh}[activation]())
    return torch.nn.Sequential(*layers)


def run_case(case):
    """Mean milliseconds per iteration of forward (inference, no autograd) or forward+backward."""
    set_threads(case["threads"])
    torch.manual_seed(0)
    model = build(case["sizes"], case.get("activation", "silu"))
    x = torch.randn(case["batch"], case["sizes"][0])
    grad_out = torch.randn(case["batch"], case["sizes"][-1])
    backward = case["mode"] == "forward_backward"

    def step():
        if backward:
            model.zero_grad(set_to_none=True)
            model(x).backward(grad_out)
        else:
            with torch.no_grad():
                model(x)

    for _ in range(case.get("warmup", 1)):
        step()
    iterations = case.get("iterations", 3)
    start = time.perf_counter()
    for _ in range(iterations):
        step()
    elapsed = time.perf_counter() - start
    return {"ms": 1e3 * elapsed / iterations, "torch": torch.__version__, "blas": blas_library()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--case", help='one case as JSON, e.g. {"sizes":[358,2048,1024,512,32],'
                        '"mode":"forward","batch":1024,"threads":1}')
    args = parser.parse_args()
    if args.case:
        print(json.dumps(run_case(json.loads(args.case))))
        return
    for line in sys.stdin:
        if not line.strip():
            continue
        try:
            reply = run_case(json.loads(line))
        except Exception as error:  # the driver reports it; one bad case must not end the run
            reply = {"error": str(error)}
        print(json.dumps(reply), flush=True)


if __name__ == "__main__":
    main()
