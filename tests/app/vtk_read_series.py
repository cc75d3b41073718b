# Run by test_exports.cpp with Debian's python3-vtk9: /usr/bin/python3 THIS SERIES.pvd OUT.
# The .pvd is the collection's XML (vtkPVDReader is ParaView's, not VTK's);
# every .vtu is read by VTK's own vtkXMLUnstructuredGridReader. Writes:
#   frame K TIME POINTS CELLS HEXES LINES OTHER_CELLS
#   u|v|f K POINT x y z          point data displacement | velocity | nodal_force
#   line K CELL A B FORCE ACTIVATION
#   loc K CELL R S T x y z       vtkQuadraticHexahedron::EvaluateLocation at (R, S, T)
import os
import sys
import xml.etree.ElementTree as ElementTree

import vtk

pvd, out_path = sys.argv[1], sys.argv[2]
datasets = ElementTree.parse(pvd).getroot().find("Collection").findall("DataSet")
pcoords = [(0.2, 0.3, 0.7), (0.5, 0.5, 0.5), (0.9, 0.15, 0.4), (1.0, 0.0, 0.5)]

with open(out_path, "w") as out:
    for k, ds in enumerate(datasets):
        reader = vtk.vtkXMLUnstructuredGridReader()
        reader.SetFileName(os.path.join(os.path.dirname(pvd), ds.get("file")))
        reader.Update()
        grid = reader.GetOutput()
        types = [grid.GetCellType(c) for c in range(grid.GetNumberOfCells())]
        hexes = types.count(vtk.VTK_QUADRATIC_HEXAHEDRON)
        lines = types.count(vtk.VTK_LINE)
        out.write("frame %d %.17g %d %d %d %d %d\n" % (k, float(ds.get("timestep")), grid.GetNumberOfPoints(),
                                                      grid.GetNumberOfCells(), hexes, lines, len(types) - hexes - lines))
        point_data = grid.GetPointData()
        for tag, name in (("u", "displacement"), ("v", "velocity"), ("f", "nodal_force")):
            array = point_data.GetArray(name)
            if array is None:
                continue
            for p in range(array.GetNumberOfTuples()):
                out.write("%s %d %d %.17g %.17g %.17g\n" % ((tag, k, p) + array.GetTuple3(p)))
        force = grid.GetCellData().GetArray("fiber_force")
        activation = grid.GetCellData().GetArray("activation")
        for c, t in enumerate(types):
            cell = grid.GetCell(c)
            if t == vtk.VTK_LINE and force is not None and activation is not None:
                out.write("line %d %d %d %d %.17g %.17g\n" % (k, c, cell.GetPointId(0), cell.GetPointId(1),
                                                             force.GetValue(c), activation.GetValue(c)))
            if t == vtk.VTK_QUADRATIC_HEXAHEDRON and k in (0, len(datasets) - 1):
                for r in pcoords:
                    x = [0.0, 0.0, 0.0]
                    weights = [0.0] * 20
                    cell.EvaluateLocation(vtk.mutable(0), list(r), x, weights)
                    out.write("loc %d %d %.17g %.17g %.17g %.17g %.17g %.17g\n" % ((k, c) + r + tuple(x)))
