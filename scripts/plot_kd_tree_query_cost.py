#!/usr/bin/python3
"""Plot of the ch. 2 study: records examined and query time against n, from kd_tree_query_cost.csv.

usage: /usr/bin/python3 scripts/plot_kd_tree_query_cost.py CSV PNG  (Debian python3-matplotlib)
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(csv_path, png_path):
    rows = list(csv.DictReader(open(csv_path)))
    fig, axes = plt.subplots(2, 2, figsize=(12, 9))
    for col, d in enumerate(("2", "3")):
        for splitter, style in (("sliding_midpoint", "-"), ("median_of_max_spread", "--")):
            for k, color in (("1", "tab:blue"), ("8", "tab:orange"), ("16", "tab:green")):
                sel = [r for r in rows if r["d"] == d and r["splitter"] == splitter and r["k"] == k
                       and r["b"] == "10" and r["distribution"] in ("cube", "square")]
                sel.sort(key=lambda r: int(r["n"]))
                n = [int(r["n"]) for r in sel]
                axes[0][col].plot(n, [float(r["records_examined"]) for r in sel], style, color=color,
                                  label=f"k={k}, {splitter}")
                axes[1][col].plot(n, [float(r["query_microseconds"]) for r in sel], style, color=color,
                                  label=f"k={k}, {splitter}")
                if splitter == "sliding_midpoint" and sel:
                    axes[0][col].axhline(float(sel[0]["bound_2_6"]), color=color, linestyle=":", linewidth=1)
        axes[0][col].set_title(f"d = {d}, uniform, b = 10: records examined (dotted: bound 2.6)")
        axes[1][col].set_title(f"d = {d}, uniform, b = 10: time per query")
        for row in (0, 1):
            axes[row][col].set_xscale("log")
            axes[row][col].set_xlabel("n (log scale)")
            axes[row][col].legend(fontsize=7)
        axes[0][col].set_ylabel("records per query")
        axes[1][col].set_ylabel("microseconds per query")
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
