#!/usr/bin/python3
"""Turns `mpyr bench nn --json` output into the Markdown table of docs/performance-nn.md.

Usage: mpyr bench nn --json > nn.json && python3 bench/nn/perf_table.py nn.json
"""
import json
import sys


def main():
    with open(sys.argv[1]) as source:
        data = json.load(source)
    print(f"GEMM backend of nn: {data['gemm_backend']}; PyTorch {data['torch']} "
          f"({data['torch_blas']}); best of {data['rounds']} interleaved rounds.\n")
    print("| network | mode | batch | threads | ours ms | ours GFLOP/s | best raw GEMM GFLOP/s "
          "(backend) | ours / GEMM peak | torch ms | torch / ours |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for case in data["cases"]:
        torch_ms = case.get("torch_ms")
        ratio = case.get("torch_over_ours")
        print(f"| {case['network']} | {case['mode']} | {case['batch']} | {case['threads']} | "
              f"{case['ours_ms']:.2f} | {case['ours_gflops']:.1f} | "
              f"{case['gemm_peak_gflops']:.1f} ({case['gemm_peak_backend']}) | "
              f"{case['ours_gflops'] / case['gemm_peak_gflops']:.0%} | "
              f"{'-' if torch_ms is None else f'{torch_ms:.2f}'} | "
              f"{'-' if ratio is None else f'{ratio:.2f}'} |")
    ratios = [c["torch_over_ours"] for c in data["cases"] if c.get("torch_over_ours")]
    if ratios:
        below = [c["name"] for c in data["cases"] if c.get("torch_over_ours", 2) < 1.0]
        print(f"\n{len(ratios) - len(below)} of {len(ratios)} cases at or faster than PyTorch; "
              f"torch/ours from {min(ratios):.2f} to {max(ratios):.2f}."
              + (f" Slower: {', '.join(below)}." if below else ""))


if __name__ == "__main__":
    main()
