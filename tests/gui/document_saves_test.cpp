// What the docks store goes through WorkbenchDocument and reaches the project
// file: a run (read back by a second connection, as another program would) and
// the GPDM, which replaces the one before.
#include <gtest/gtest.h>

#include "app/gui/workbench_document.h"
#include "core/export/flight_gpdm.h"
#include "tests/gui/gui_test_support.h"
#include "tests/support/scene.h"

namespace chiro::gui {
namespace {

exporting::ProjectGpdm SmallModel(int latent_dim, std::int64_t run_id) {
  exporting::ProjectGpdm gpdm;
  gpdm.model.Y = Eigen::MatrixXd::Random(4, 2);
  gpdm.model.mean = Eigen::RowVectorXd::Random(2);
  gpdm.model.w = Eigen::VectorXd::Ones(2);
  gpdm.model.X = Eigen::MatrixXd::Random(4, latent_dim);
  gpdm.run_id = run_id;
  gpdm.frames = {0, 1, 2, 3};
  gpdm.dofs = {3, 4};
  return gpdm;
}

TEST(DocumentSaves, ARunAndTheGpdmAreWrittenThroughTheDocumentIntoTheProjectFile) {
  const std::string project = test::MakeSmallDemo(test::MakeTempDir() + "/demo");
  auto document = WorkbenchDocument::Open(project);
  ASSERT_TRUE(document) << document.error().message;
  session::SavedRun run;
  run.name = "by hand";
  run.method = "ci";
  run.settings_json = R"({"method":"ci"})";
  run.summary_json = "{}";
  run.states_csv = "frame\n0\n";
  const auto first = (*document)->SaveRun(run);
  ASSERT_TRUE(first) << first.error().message;
  run.name = "again";
  const auto second = (*document)->SaveRun(run);
  ASSERT_TRUE(second) << second.error().message;
  EXPECT_GT(*second, *first);
  ASSERT_TRUE((*document)->SaveGpdm(SmallModel(2, *first)));
  const exporting::ProjectGpdm replacing = SmallModel(3, *second);
  ASSERT_TRUE((*document)->SaveGpdm(replacing));

  auto reopened = session::Project::Open(project);  // a second connection, while the document is open
  ASSERT_TRUE(reopened) << reopened.error().message;
  const auto runs = reopened->Runs(/*with_states=*/true);
  ASSERT_TRUE(runs);
  ASSERT_EQ(runs->size(), 2U);
  EXPECT_EQ((*runs)[0].id, *first);
  EXPECT_EQ((*runs)[0].name, "by hand");
  EXPECT_EQ((*runs)[1].name, "again");
  EXPECT_EQ((*runs)[1].states_csv, "frame\n0\n");
  const auto gpdm = exporting::LoadProjectGpdm(*reopened);
  ASSERT_TRUE(gpdm) << gpdm.error().message;
  ASSERT_TRUE(*gpdm);
  EXPECT_EQ((*gpdm)->run_id, *second) << "the later model replaced the first";
  EXPECT_TRUE((*gpdm)->model.X.isApprox(replacing.model.X, 1e-12));
  EXPECT_EQ((*document)->project().Runs(/*with_states=*/false)->size(), 2U) << "the document reads what it wrote";
}

}  // namespace
}  // namespace chiro::gui
