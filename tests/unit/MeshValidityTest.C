// Unit tests: rbfq::MeshValidity, OpenFOAM's validity rules (VSMALL 1e-300,
// SMALL 1e-15), shared by the motion check and MeshQuality

#include "MeshValidity.H"

#include <gtest/gtest.h>

#include <cmath>

TEST(MeshValidity, VolumesAndAreasBelowVSMALL)
{
    EXPECT_TRUE(rbfq::MeshValidity::badVolume(-1));
    EXPECT_TRUE(rbfq::MeshValidity::badVolume(0));
    EXPECT_TRUE(rbfq::MeshValidity::badVolume(1e-301));
    EXPECT_FALSE(rbfq::MeshValidity::badVolume(1e-300));
    EXPECT_FALSE(rbfq::MeshValidity::badVolume(1e-20));
    EXPECT_TRUE(rbfq::MeshValidity::badArea(0));
    EXPECT_FALSE(rbfq::MeshValidity::badArea(1e-299));
}


TEST(MeshValidity, PyramidsAndOrthogonalityAgainstSMALL)
{
    // The owner's pyramid must be negative (the cell centre behind the
    // face, against its area vector), the neighbour's positive, within
    // SMALL
    EXPECT_EQ(rbfq::MeshValidity::pyramidVolume(3), (1.0/3.0)*3);
    EXPECT_FALSE(rbfq::MeshValidity::wrongOwnerPyramid(-1));
    EXPECT_FALSE(rbfq::MeshValidity::wrongOwnerPyramid(1e-15));
    EXPECT_TRUE(rbfq::MeshValidity::wrongOwnerPyramid(2e-15));
    EXPECT_FALSE(rbfq::MeshValidity::wrongNeighbourPyramid(1));
    EXPECT_FALSE(rbfq::MeshValidity::wrongNeighbourPyramid(-1e-15));
    EXPECT_TRUE(rbfq::MeshValidity::wrongNeighbourPyramid(-2e-15));

    EXPECT_TRUE(rbfq::MeshValidity::nonOrthogonal(-0.5));
    EXPECT_TRUE(rbfq::MeshValidity::nonOrthogonal(1e-15));
    EXPECT_FALSE(rbfq::MeshValidity::nonOrthogonal(2e-15));
    EXPECT_FALSE(rbfq::MeshValidity::nonOrthogonal(std::cos(89.9*M_PI/180)));
}
