// The ParaView script written beside every VTK series (open_in_paraview.py): its text.
#include "render/vtk_export.h"

#include <string>

namespace render {

namespace {

// pvpython and ParaView's Python shell; paraview.simple only. Display properties that ParaView
// versions spell differently are set through set_if_known (ParaView 5.11: ShaderPreset,
// ScaleByArray, SetScaleArray, UseScaleFunction, GaussianRadius of the Point Gaussian display).
constexpr const char* kParaViewScript =
    R"PY(# FluidBed: opens the ParaView files of this folder with a useful look (written by FluidBed).
#
#   pvpython open_in_paraview.py          a window of its own, open until you close it
#   paraview --script=open_in_paraview.py
#   ParaView: View > Python Shell > Run Script, and pick this file
#
# particles.pvd  one sphere per particle, of its `radius` (Point Gaussian), coloured by `group`
# gas.pvd        (once the gas is on) the void fraction `eps` on the gas cells, drawn beside the
#                column as in FluidBed's frames ("gas beside": a Transform of "gas", which keeps
#                the column's coordinates and is hidden; show it to see the gas over the bed)
# column.vtp     the box as lines and the distributor (Z = 0) filled, coloured by `part`
#
# Column frame, metres: X depth, Y width, Z up the column. The field data `gravity` (m/s^2) says
# where gravity points at the column's inclination; `time_since_gas_on` is -1 before the gas.
import os
import sys

from paraview.simple import *  # noqa: F401,F403  ParaView's documented scripting module

try:
    HERE = os.path.dirname(os.path.abspath(__file__))
except NameError:  # pasted into a shell: run it from this folder
    HERE = os.getcwd()


def set_if_known(proxy, name, value):
    """Sets a property that another ParaView version may lack or spell otherwise."""
    try:
        setattr(proxy, name, value)
    except (AttributeError, ValueError):
        pass


view = GetActiveViewOrCreate("RenderView")
column = OpenDataFile(os.path.join(HERE, "column.vtp"))
RenameSource("column", column)
column.UpdatePipeline()  # else the bounds are not known yet
x0, x1, y0, y1, z0, z1 = column.GetDataInformation().GetBounds()

particles = OpenDataFile(os.path.join(HERE, "particles.pvd"))
RenameSource("particles", particles)
particles_display = Show(particles, view)
particles_display.SetRepresentationType("Point Gaussian")
set_if_known(particles_display, "ShaderPreset", "Sphere")
set_if_known(particles_display, "ScaleByArray", 1)
set_if_known(particles_display, "SetScaleArray", ["POINTS", "radius"])
set_if_known(particles_display, "UseScaleFunction", 0)  # the radius as it is, in metres
set_if_known(particles_display, "GaussianRadius", 1.0)
ColorBy(particles_display, ("POINTS", "group"))

gas_pvd = os.path.join(HERE, "gas.pvd")
if os.path.exists(gas_pvd):
    gas = OpenDataFile(gas_pvd)
    RenameSource("gas", gas)
    beside = Transform(Input=gas)
    RenameSource("gas beside", beside)
    beside.Transform.Translate = [0.0, 1.2 * (y1 - y0), 0.0]
    gas_display = Show(beside, view)
    gas_display.SetRepresentationType("Surface")
    ColorBy(gas_display, ("CELLS", "eps"))
    gas_display.SetScalarBarVisibility(view, True)

column_display = Show(column, view)
column_display.SetRepresentationType("Surface")
ColorBy(column_display, ("CELLS", "part"))
set_if_known(column_display, "LineWidth", 2.0)

GetAnimationScene().UpdateAnimationUsingDataTimeSteps()
SetActiveSource(particles)
# Through the depth (from +X), Y to the right, Z up: the column as FluidBed draws it upright.
view.CameraFocalPoint = [0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * (z0 + z1)]
view.CameraPosition = [x1 + 4.0 * (z1 - z0), 0.5 * (y0 + y1), 0.5 * (z0 + z1)]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.ResetCamera()
Render(view)

# pvpython ends with the script: keep its window until it is closed. ParaView's own shell has
# a window already (and no command-line arguments).
if __name__ == "__main__" and sys.argv and sys.argv[0].endswith("open_in_paraview.py"):
    try:
        Interact(view)
    except Exception:  # no interactive window (e.g. pvpython --force-offscreen-rendering)
        pass
)PY";

}  // namespace

std::string paraview_script() { return kParaViewScript; }

}  // namespace render
