#include "widgets/vtk_layers.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkProperty.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

namespace chiro::widgets {
namespace {

vtkSmartPointer<vtkUnsignedCharArray> Colours() {
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetNumberOfComponents(3);
  colours->SetName("colours");
  return colours;
}

void Add(vtkUnsignedCharArray& colours, const QColor& c) {
  const unsigned char rgb[3] = {static_cast<unsigned char>(c.red()), static_cast<unsigned char>(c.green()),
                                static_cast<unsigned char>(c.blue())};
  colours.InsertNextTypedTuple(rgb);
}

}  // namespace

void SetPoints(vtkPolyData& poly, const std::vector<Eigen::Vector3d>& xs, const std::vector<QColor>& colours) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto rgb = Colours();
  for (size_t i = 0; i < xs.size(); ++i) {
    if (!xs[i].allFinite()) continue;
    points->InsertNextPoint(xs[i].data());
    Add(*rgb, colours[i]);
  }
  poly.SetPoints(points);
  poly.GetPointData()->SetScalars(rgb);
  poly.Modified();
}

// Degenerate segments: two DH frames at one joint.
void SetSegments(vtkPolyData& poly, const std::vector<SceneSegment>& segments) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto rgb = Colours();
  for (size_t i = 0; i < segments.size(); ++i) {
    const SceneSegment& s = segments[i];
    if (!s.a.allFinite() || !s.b.allFinite() || (s.a - s.b).norm() < 1e-6) continue;
    const vtkIdType ids[2] = {points->InsertNextPoint(s.a.data()), points->InsertNextPoint(s.b.data())};
    lines->InsertNextCell(2, ids);
    Add(*rgb, s.colour);
  }
  poly.SetPoints(points);
  poly.SetLines(lines);
  poly.GetCellData()->SetScalars(rgb);
  poly.Modified();
}

void GlyphLayer::Build(vtkRenderer& renderer, vtkAlgorithm& shape) {
  mapper->SetInputData(points);
  mapper->SetSourceConnection(shape.GetOutputPort());
  mapper->ScalingOff();
  mapper->SetColorModeToDirectScalars();
  actor->SetMapper(mapper);
  renderer.AddActor(actor);
}

void LineLayer::Build(vtkRenderer& renderer) {
  mapper->SetInputData(lines);
  mapper->SetColorModeToDirectScalars();
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();  // lines have no normals: lit, they come out dim and grey
  renderer.AddActor(actor);
}

}  // namespace chiro::widgets
