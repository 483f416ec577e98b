#include "widgets/study/study_tree_model.h"

#include <QAbstractItemModelTester>
#include <gtest/gtest.h>

#include "tests/widgets/test_study.h"

namespace intentscope::widgets {
namespace {

std::shared_ptr<const study::Study> TestStudy() {
  return std::make_shared<const study::Study>(testing::MakeTestStudy().study);
}

TEST(StudyTreeModelTest, PassesQtsModelConsistencyChecks) {
  StudyTreeModel model;
  QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::Fatal);
  model.setStudy(TestStudy());
  model.setStudy(nullptr);
  model.setStudy(TestStudy());
}

TEST(StudyTreeModelTest, ShowsParticipantsBlocksAndTrialsWithTypeAndTargets) {
  StudyTreeModel model;
  model.setStudy(TestStudy());
  ASSERT_EQ(model.rowCount(), 1);
  const QModelIndex participant = model.index(0, StudyTreeModel::kName);
  EXPECT_EQ(model.data(participant).toString(), "P01");
  ASSERT_EQ(model.rowCount(participant), 2);
  const QModelIndex leftBlock = model.index(1, StudyTreeModel::kName, participant);
  EXPECT_EQ(model.data(leftBlock).toString(), "left hand");
  EXPECT_EQ(model.data(model.index(1, StudyTreeModel::kBlockType, participant)).toString(), "left");
  ASSERT_EQ(model.rowCount(leftBlock), 2);
  const QModelIndex trial = model.index(1, StudyTreeModel::kName, leftBlock);
  EXPECT_EQ(model.data(trial).toString(), "P01-left-01");
  EXPECT_EQ(model.data(model.index(1, StudyTreeModel::kPickTarget, leftBlock)).toString(), "a0");
  EXPECT_EQ(model.data(model.index(1, StudyTreeModel::kPlaceTarget, leftBlock)).toString(), "b2");
  EXPECT_EQ(model.data(model.index(1, StudyTreeModel::kDuration, leftBlock)).toString(), "2.00");
  EXPECT_EQ(model.rowCount(trial), 0);
  EXPECT_EQ(model.parent(trial), leftBlock);
  EXPECT_EQ(model.parent(leftBlock), participant);
  ASSERT_NE(model.trialAt(trial), nullptr);
  EXPECT_EQ(model.trialAt(trial)->info.id, "P01-left-01");
  EXPECT_EQ(model.trialAt(leftBlock), nullptr);
  EXPECT_EQ(model.data(trial, StudyTreeModel::TrialIdRole).toString(), "P01-left-01");
  EXPECT_FALSE(model.data(leftBlock, StudyTreeModel::TrialIdRole).isValid());
}

TEST(StudyTreeModelTest, FindsTrialsById) {
  StudyTreeModel model;
  model.setStudy(TestStudy());
  const QModelIndex index = model.indexOfTrial("P01-right-01");
  ASSERT_TRUE(index.isValid());
  EXPECT_EQ(index.row(), 1);
  EXPECT_EQ(model.data(model.parent(index)).toString(), "right hand");
  EXPECT_FALSE(model.indexOfTrial("no-such-trial").isValid());
}

}  // namespace
}  // namespace intentscope::widgets
