"""curvature-cycles --basis shortest as a user runs it, on generated genus-2 and genus-3
meshes: the exact basis equals the optimum of a brute-force oracle written here
(independently of the core: cohomology by GF(2) linear algebra, every sigma(x, e) from
scipy's Dijkstra), the default (paper) basis and the certified basis are never shorter,
the certified one is within its bound, 2g cycles, and --pair finds a full-rank
intersection form; --weights, --merge and --partners combine with it; bad values fail."""
import json
import os
import subprocess
import sys

from checker import Checker
from cli_run import TMP
from cli_run import run as cli_run

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

MAKE_MESH = os.environ["CURVATURECYCLES_MAKE_TEST_MESH"]
check = Checker("TestShortestBasisCommandLine.py")


def run(*args):
    return cli_run(*args, timeout=300)


def read_off(path):
    with open(path) as f:
        words = [w for line in f if not line.startswith("#") for w in line.split()]
    nv, nf = int(words[1]), int(words[2])
    pts = np.array(words[4:4 + 3 * nv], dtype=float).reshape(nv, 3)
    faces, at = [], 4 + 3 * nv
    for _ in range(nf):
        k = int(words[at])
        faces.append([int(w) for w in words[at + 1:at + 1 + k]])
        at += 1 + k
    return pts, faces


def reduce(vector, basis):
    """vector reduced by a GF(2) basis {pivot bit: row} (rows are Python ints)."""
    while vector:
        top = vector.bit_length() - 1
        if top not in basis:
            return vector
        vector ^= basis[top]
    return 0


def cohomology_basis(nv, edges, faces_as_edges, genus):
    """2g cocycles (edge bit masks summing to 0 on every face) independent modulo the
    coboundaries of the vertices: a basis of H^1(surface; Z/2)."""
    ne = len(edges)
    rows = {}
    for f in faces_as_edges:
        r = reduce(sum(1 << e for e in set(f)), rows)
        if r:
            rows[r.bit_length() - 1] = r
    # Back-substitute so that each pivot column appears in its row only.
    pivots = sorted(rows)
    for p in pivots:
        for q in pivots:
            if q != p and (rows[q] >> p) & 1:
                rows[q] ^= rows[p]
    free = [j for j in range(ne) if j not in rows]
    null = []
    for j in free:
        v = 1 << j
        for p, r in rows.items():
            if (r >> j) & 1:
                v |= 1 << p
        null.append(v)
    coboundary = {}
    incident = [0] * nv
    for e, (a, b) in enumerate(edges):
        incident[a] |= 1 << e
        incident[b] |= 1 << e
    for v in range(nv):
        r = reduce(incident[v], coboundary)
        if r:
            coboundary[r.bit_length() - 1] = r
    classes = []
    for z in null:
        r = reduce(z, coboundary)
        if r:
            coboundary[r.bit_length() - 1] = r
            classes.append(z)
    check(len(classes) == 2 * genus, "oracle: H^1 has rank 2g (%d)" % len(classes))
    return classes


def oracle_optimum(path, genus):
    """Total length of the shortest homology basis: the greedy over every sigma(x, e)."""
    pts, faces = read_off(path)
    nv = len(pts)
    index, edges, faces_as_edges = {}, [], []
    for f in faces:
        fe = []
        for i in range(len(f)):
            key = tuple(sorted((f[i], f[(i + 1) % len(f)])))
            if key not in index:
                index[key] = len(edges)
                edges.append(key)
            fe.append(index[key])
        faces_as_edges.append(fe)
    a = np.array([e[0] for e in edges])
    b = np.array([e[1] for e in edges])
    w = np.linalg.norm(pts[a] - pts[b], axis=1)
    graph = csr_matrix((np.concatenate([w, w]), (np.concatenate([a, b]), np.concatenate([b, a]))),
                       shape=(nv, nv))
    dist, pred = dijkstra(graph, directed=True, return_predecessors=True)
    zeta = np.zeros(len(edges), dtype=np.int64)
    for k, z in enumerate(cohomology_basis(nv, edges, faces_as_edges, genus)):
        for e in range(len(edges)):
            if (z >> e) & 1:
                zeta[e] |= 1 << k
    # Class of the tree path root -> v, by prefix sums in order of distance.
    prefix = np.zeros((nv, nv), dtype=np.int64)
    for x in range(nv):
        for v in np.argsort(dist[x], kind="stable"):
            if v != x:
                u = pred[x, v]
                prefix[x, v] = prefix[x, u] ^ zeta[index[tuple(sorted((u, v)))]]
    lengths = (dist[:, a] + dist[:, b] + w[None, :]).ravel()
    classes = (prefix[:, a] ^ prefix[:, b] ^ zeta[None, :]).ravel()
    keep = classes != 0
    lengths, classes = lengths[keep], classes[keep]
    span, total, kept = {0}, 0.0, 0
    for i in np.argsort(lengths, kind="stable"):
        c = int(classes[i])
        if c not in span:
            span |= {s ^ c for s in span}
            total += lengths[i]
            kept += 1
            if kept == 2 * genus:
                break
    return total


def cycles(path, *flags):
    rc, stdout, stderr = run(path, "-o", os.path.join(TMP, "sb.vtp"), "--json", *flags)
    check(rc == 0, "%s %s: exit 0 (%d, %s)" % (path, flags, rc, stderr.strip()))
    return json.loads(stdout) if stdout else {"cycles": []}


def full_rank_mod2(matrix):
    rows = {}
    for row in matrix:
        r = reduce(sum((int(x) & 1) << j for j, x in enumerate(row)), rows)
        if r:
            rows[r.bit_length() - 1] = r
    return len(rows) == len(matrix)


for case, faces, genus in (("pretzel2-3k", "500", 2), ("pretzel3-3k", "800", 3)):
    mesh = os.path.join(TMP, case + "-small.off")
    subprocess.run([MAKE_MESH, case, "--faces", faces, "-o", mesh], check=True, capture_output=True)
    optimum = oracle_optimum(mesh, genus)
    paper = cycles(mesh)
    exact = cycles(mesh, "--basis", "shortest", "--basis-tolerance", "0")
    certified = cycles(mesh, "--basis", "shortest")
    total = {name: sum(c["length"] for c in r["cycles"])
             for name, r in (("paper", paper), ("exact", exact), ("certified", certified))}
    for name, r in (("paper", paper), ("exact", exact), ("certified", certified)):
        check(len(r["cycles"]) == 2 * genus, "%s %s: 2g cycles" % (case, name))
    check(paper.get("basis") == "paper" and paper.get("basis_optimal") is None,
          case + ": the paper's basis says so, with no optimality claim")
    check(exact.get("basis") == "shortest" and exact.get("basis_optimal") is True
          and exact.get("basis_bound") == 1, case + ": exact basis reported optimal, bound 1")
    check(abs(total["exact"] - optimum) <= 1e-9 * optimum,
          "%s: exact total %.12g equals the oracle's optimum %.12g" % (case, total["exact"], optimum))
    check(total["paper"] >= optimum - 1e-9, case + ": the paper's basis is not shorter than the optimum")
    bound = certified.get("basis_bound") or 0.0
    check(certified.get("basis_optimal") in (True, False) and bound >= 1.0,
          case + ": certified basis reports a bound >= 1")
    check(optimum * (1 - 1e-12) <= total["certified"] <= bound * optimum * (1 + 1e-9),
          "%s: certified total %.6g within [optimum, bound x optimum] (%.6g, %.6g)"
          % (case, total["certified"], optimum, bound))
    check(all(abs(c["weighted_length"] - c["length"]) <= 1e-9 * c["length"] for c in exact["cycles"]),
          case + ": without weights the metric is Euclidean length")
    # Pairing on the shortest basis: a full-rank intersection form over Z/2.
    paired = cycles(mesh, "--basis", "shortest", "--basis-tolerance", "0", "--pair")
    matrix = paired.get("intersection_matrix", [])
    check(len(matrix) == 2 * genus and full_rank_mod2(matrix), case + ": --pair full-rank intersection form")
    check(all("pair" in c for c in paired["cycles"]), case + ": --pair pairs every cycle")
    # Curvature metric: the shortest basis is no longer than the paper's in that metric.
    for field in ("min", "max"):
        weighted_paper = cycles(mesh, "--weights", field)
        weighted = cycles(mesh, "--weights", field, "--basis", "shortest", "--basis-tolerance", "0")
        wp = sum(c["weighted_length"] for c in weighted_paper["cycles"])
        ws = sum(c["weighted_length"] for c in weighted["cycles"])
        check(len(weighted["cycles"]) == 2 * genus and weighted.get("basis_optimal") is True,
              "%s --weights %s: 2g cycles, optimal" % (case, field))
        check(ws <= wp + 1e-9 * wp, "%s --weights %s: shortest %.6g <= paper %.6g in the weighted metric"
              % (case, field, ws, wp))
    # Sec. 4.2 accepts the two shortest bases: a mixed basis, or (documented) the min set
    # when no choice of one cycle per pair is complete; a basis with a full-rank form either way.
    merged = cycles(mesh, "--basis", "shortest", "--merge")
    check(len(merged["cycles"]) == 2 * genus and merged.get("merged") in (True, False)
          and full_rank_mod2(merged.get("intersection_matrix", [])),
          case + ": --merge of the min and max shortest bases: 2g cycles, full rank")
    partners = cycles(mesh, "--basis", "shortest", "--weights", "min", "--partners", "shortest")
    check(len(partners["cycles"]) == 2 * genus and "basis_bound" in partners,
          case + ": --partners shortest with --basis shortest")

# Text report and help.
rc, stdout, _ = run(mesh, "-o", os.path.join(TMP, "sb.vtp"), "--basis", "shortest", "--basis-tolerance", "0")
check(rc == 0 and "basis: shortest (proven optimal)" in stdout, "text report names the basis")
rc, stdout, _ = run("--help")
check("--basis paper|shortest" in stdout and "--basis-tolerance T" in stdout and "[paper]" in stdout
      and "[0.05]" in stdout, "--help lists --basis and --basis-tolerance with their defaults")
# Bad values.
for flags in (("--basis", "fastest"), ("--basis-tolerance", "-1"), ("--basis-tolerance", "nan")):
    rc, _, stderr = run(mesh, "-o", os.path.join(TMP, "sb.vtp"), *flags)
    check(rc == 1 and stderr.strip() != "", "bad value %s: exit 1 with a reason" % (flags,))

sys.exit(check.result())
