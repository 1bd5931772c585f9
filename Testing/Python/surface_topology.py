"""Topology of a vtkPolyData's polygons, counted from scratch for the Python tests (an
oracle independent of the module's core): the Euler characteristic V - E + F and the
number of boundary loops (connected components of the edges used by one polygon)."""


def edge_uses(pd):
    """{(a, b): how many polygons of pd use the edge a-b}, a < b."""
    edges = {}
    for c in range(pd.GetNumberOfCells()):
        ids = pd.GetCell(c).GetPointIds()
        n = ids.GetNumberOfIds()
        for k in range(n):
            e = tuple(sorted((ids.GetId(k), ids.GetId((k + 1) % n))))
            edges[e] = edges.get(e, 0) + 1
    return edges


def topology(pd):
    """(Euler characteristic, number of boundary loops) of the polygons of pd."""
    edges = edge_uses(pd)
    used = {p for e in edges for p in e}
    boundary = [e for e, count in edges.items() if count == 1]
    parent = {p: p for e in boundary for p in e}

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for a, b in boundary:
        parent[find(a)] = find(b)
    loops = len({find(p) for p in parent})
    return len(used) - len(edges) + pd.GetNumberOfCells(), loops
