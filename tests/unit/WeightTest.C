// Unit tests: the weighting functions of the hybrid blend (rbfq::Weight)

#include "Weight.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace
{

const char* const ourNames[4] =
    {"Gaussian", "WendlandC0", "WendlandC2", "exponential"};

} // End anonymous namespace


TEST(Weight, NamesAreRegistered)
{
    const std::vector<std::string> names = rbfq::Weight::names();
    for (int i = 0; i < 4; ++i)
    {
        EXPECT_TRUE
        (
            std::find(names.begin(), names.end(), ourNames[i]) != names.end()
        ) << ourNames[i];
        const std::unique_ptr<rbfq::Weight> w =
            rbfq::Weight::New(ourNames[i], rbfq::WeightParameters());
        EXPECT_EQ(w->type(), ourNames[i]);
    }
}


TEST(Weight, OneAtZeroAndDecreasing)
{
    const double eps[3] = {0.1, 1, 7.5};
    const double dMax[3] = {0.01, 1, 30};
    for (int i = 0; i < 4; ++i)
    {
        for (int k = 0; k < 3; ++k)
        {
            const std::unique_ptr<rbfq::Weight> w = rbfq::Weight::New
            (
                ourNames[i], rbfq::WeightParameters(eps[k], dMax[k])
            );
            EXPECT_EQ(w->value(0), 1.0) << ourNames[i];
            EXPECT_EQ(w->value(-1), 1.0) << ourNames[i];

            const double range = w->usesMaxDistance() ? dMax[k] : 5/eps[k];
            double prev = 1;
            for (int s = 1; s <= 200; ++s)
            {
                const double v = w->value(range*s/200.0);
                EXPECT_LT(v, prev) << ourNames[i] << " at " << range*s/200.0;
                EXPECT_GE(v, 0);
                if (v < prev) prev = v;
                if (s < 200 || !w->usesMaxDistance()) continue;
                EXPECT_EQ(v, 0.0);          // Wendland: 0 at d_max
            }
            if (w->usesMaxDistance())
            {
                EXPECT_EQ(w->value(2*dMax[k]), 0.0);
            }
        }
    }
}


TEST(Weight, KnownValues)
{
    const rbfq::WeightParameters p(2, 2);   // eps = 2, d_max = 2

    // exp(-(eps d)^2), eps d = 0.6
    EXPECT_NEAR(rbfq::Weight::New("Gaussian", p)->value(0.3), std::exp(-0.36), 1e-15);
    EXPECT_NEAR(rbfq::Weight::New("Gaussian", p)->value(1.5), std::exp(-9.0), 1e-18);

    // exp(-eps d)
    EXPECT_NEAR(rbfq::Weight::New("exponential", p)->value(0.3), std::exp(-0.6), 1e-15);
    EXPECT_NEAR(rbfq::Weight::New("exponential", p)->value(2.5), std::exp(-5.0), 1e-17);

    // xi = 0.25: (0.75)^2 = 0.5625; (0.75)^4 (1 + 1) = 0.6328125
    EXPECT_NEAR(rbfq::Weight::New("WendlandC0", p)->value(0.5), 0.5625, 1e-15);
    EXPECT_NEAR(rbfq::Weight::New("WendlandC2", p)->value(0.5), 0.6328125, 1e-15);
    // xi = 0.5: 0.25; 0.0625*3 = 0.1875
    EXPECT_NEAR(rbfq::Weight::New("WendlandC0", p)->value(1.0), 0.25, 1e-15);
    EXPECT_NEAR(rbfq::Weight::New("WendlandC2", p)->value(1.0), 0.1875, 1e-15);
    // beyond d_max
    EXPECT_EQ(rbfq::Weight::New("WendlandC0", p)->value(3.0), 0.0);
    EXPECT_EQ(rbfq::Weight::New("WendlandC2", p)->value(3.0), 0.0);

    // Wendland does not use eps, Gaussian/exponential not d_max
    EXPECT_NEAR
    (
        rbfq::Weight::New("WendlandC2", rbfq::WeightParameters(100, 2))->value(1.0),
        0.1875,
        1e-15
    );
    EXPECT_NEAR
    (
        rbfq::Weight::New("Gaussian", rbfq::WeightParameters(2, 1e-3))->value(0.3),
        std::exp(-0.36),
        1e-15
    );
    EXPECT_FALSE(rbfq::Weight::New("Gaussian", p)->usesMaxDistance());
    EXPECT_FALSE(rbfq::Weight::New("exponential", p)->usesMaxDistance());
    EXPECT_TRUE(rbfq::Weight::New("WendlandC0", p)->usesMaxDistance());
    EXPECT_TRUE(rbfq::Weight::New("WendlandC2", p)->usesMaxDistance());
}


TEST(Weight, UnknownNameListsTheValidOnes)
{
    try
    {
        rbfq::Weight::New("gaussian", rbfq::WeightParameters());
        FAIL() << "no exception";
    }
    catch (const rbfq::InputError& e)
    {
        EXPECT_EQ(e.keyword(), "weight");
        EXPECT_TRUE(e.choices() == rbfq::Weight::names());
        const std::string msg = e.what();
        EXPECT_NE(msg.find("gaussian"), std::string::npos);
        for (int i = 0; i < 4; ++i)
        {
            EXPECT_NE(msg.find(ourNames[i]), std::string::npos) << msg;
        }
    }
}


TEST(Weight, BadParameters)
{
    const double bad[3] = {0, -1, std::nan("")};
    for (int k = 0; k < 3; ++k)
    {
        const char* const epsModels[2] = {"Gaussian", "exponential"};
        for (int i = 0; i < 2; ++i)
        {
            try
            {
                rbfq::Weight::New(epsModels[i], rbfq::WeightParameters(bad[k], 1));
                FAIL() << epsModels[i] << " accepted eps " << bad[k];
            }
            catch (const rbfq::InputError& e)
            {
                EXPECT_EQ(e.keyword(), "weightShapeParameter");
            }
        }
        const char* const dModels[2] = {"WendlandC0", "WendlandC2"};
        for (int i = 0; i < 2; ++i)
        {
            try
            {
                rbfq::Weight::New(dModels[i], rbfq::WeightParameters(1, bad[k]));
                FAIL() << dModels[i] << " accepted d_max " << bad[k];
            }
            catch (const rbfq::InputError& e)
            {
                EXPECT_EQ(e.keyword(), "maxDistance");
            }
        }
    }
}
