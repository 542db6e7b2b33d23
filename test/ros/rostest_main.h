#pragma once
// main() of a rostest client: gtest's and ROS's set-up, two spinner threads
// for the callbacks, and optionally one object the tests share (a rig of
// publishers and subscribers), made once ROS is up and gone before it goes
// down. `shared` points at it while the tests run.
#include <gtest/gtest.h>
#include <ros/ros.h>

namespace gic::test
{

inline int runRostests(int argc, char** argv, const char* node)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, node);
  ros::NodeHandle nh;  // the node is up (and ros::Time valid) before any test
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}

template <typename Shared>
int runRostests(int argc, char** argv, const char* node, Shared*& shared)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, node);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  Shared object;
  shared = &object;
  const int result = RUN_ALL_TESTS();
  shared = nullptr;
  return result;
}

}  // namespace gic::test
