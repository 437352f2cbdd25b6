// Unit tests: rbfq::Kernel and the registered kernels, against their
// formulas written out here

#include "Kernel.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace
{

const std::vector<std::string> globalNames =
{
    "Gaussian", "multiquadric", "inverseQuadratic", "inverseMultiquadric",
    "exponential", "thinPlateSpline"
};

const std::vector<std::string> compactNames =
{
    "WendlandC0", "WendlandC2", "WendlandC4", "WendlandC6",
    "CTPSC0", "CTPSC1", "CTPSC2a", "CTPSC2b"
};

//- The formula of each kernel, written independently of the library
double reference(const std::string& name, double eps, double rs, double r)
{
    const double s = eps*r;
    if (name == "Gaussian") return std::exp(-s*s);
    if (name == "multiquadric") return std::sqrt(1 + s*s);
    if (name == "inverseQuadratic") return 1/(1 + s*s);
    if (name == "inverseMultiquadric") return 1/std::sqrt(1 + s*s);
    if (name == "exponential") return std::exp(-s);
    if (name == "thinPlateSpline") return r == 0 ? 0 : r*r*std::log(r);

    const double x = r/rs;
    if (x >= 1) return 0;
    const double l = x == 0 ? 0 : std::log(x);
    if (name == "WendlandC0") return std::pow(1 - x, 2);
    if (name == "WendlandC2") return std::pow(1 - x, 4)*(4*x + 1);
    if (name == "WendlandC4")
        return std::pow(1 - x, 6)*(35.0/3*x*x + 6*x + 1);
    if (name == "WendlandC6")
        return std::pow(1 - x, 8)*(32*std::pow(x, 3) + 25*x*x + 8*x + 1);
    if (name == "CTPSC0") return std::pow(1 - x, 5);
    if (name == "CTPSC1")
        return 1 + 80.0/3*x*x - 40*std::pow(x, 3) + 15*std::pow(x, 4)
            - 8.0/3*std::pow(x, 5) + 20*x*x*l;
    if (name == "CTPSC2a")
        return 1 - 30*x*x - 10*std::pow(x, 3) + 45*std::pow(x, 4)
            - 6*std::pow(x, 5) - 60*std::pow(x, 3)*l;
    if (name == "CTPSC2b")
        return 1 - 20*x*x + 80*std::pow(x, 3) - 45*std::pow(x, 4)
            - 16*std::pow(x, 5) + 60*std::pow(x, 4)*l;
    ADD_FAILURE() << "no reference for " << name;
    return 0;
}

std::vector<std::string> allNames()
{
    std::vector<std::string> n(globalNames);
    n.insert(n.end(), compactNames.begin(), compactNames.end());
    return n;
}

} // End anonymous namespace


TEST(Kernel, AllKernelsAreRegistered)
{
    const std::vector<std::string> names = rbfq::Kernel::names();
    for (const std::string& n : allNames())
    {
        EXPECT_NE(std::find(names.begin(), names.end(), n), names.end())
            << n << " is not registered";
        EXPECT_EQ(rbfq::Kernel::New(n, rbfq::KernelParameters())->name(), n);
    }
}


TEST(Kernel, HandComputedValues)
{
    const rbfq::KernelParameters p(2.0, 4.0);
    // Gaussian at r = 0.5, eps = 2: exp(-1)
    EXPECT_NEAR(rbfq::Kernel::New("Gaussian", p)->value(0.5), std::exp(-1.0), 1e-15);
    // multiquadric at eps r = 1: sqrt(2)
    EXPECT_NEAR(rbfq::Kernel::New("multiquadric", p)->value(0.5), std::sqrt(2.0), 1e-15);
    EXPECT_NEAR(rbfq::Kernel::New("inverseQuadratic", p)->value(0.5), 0.5, 1e-15);
    EXPECT_NEAR(rbfq::Kernel::New("inverseMultiquadric", p)->value(0.5), 1/std::sqrt(2.0), 1e-15);
    EXPECT_NEAR(rbfq::Kernel::New("exponential", p)->value(0.5), std::exp(-1.0), 1e-15);
    // TPS at r = e: e^2
    EXPECT_NEAR(rbfq::Kernel::New("thinPlateSpline", p)->value(std::exp(1.0)), std::exp(2.0), 1e-13);
    // Compact kernels at xi = 0.5 (r = 2, Rs = 4)
    EXPECT_NEAR(rbfq::Kernel::New("WendlandC0", p)->value(2), 0.25, 1e-15);
    EXPECT_NEAR(rbfq::Kernel::New("WendlandC2", p)->value(2), 0.1875, 1e-15);
    // (1/2)^6 (35/12 + 3 + 1) = 83/768
    EXPECT_NEAR(rbfq::Kernel::New("WendlandC4", p)->value(2), 83.0/768, 1e-15);
    // (1/2)^8 (4 + 25/4 + 4 + 1) = 15.25/256
    EXPECT_NEAR(rbfq::Kernel::New("WendlandC6", p)->value(2), 15.25/256, 1e-15);
    EXPECT_NEAR(rbfq::Kernel::New("CTPSC0", p)->value(2), 1.0/32, 1e-15);
    // 1 + 20/3 - 5 + 15/16 - 1/12 + 5 log(1/2)
    EXPECT_NEAR
    (
        rbfq::Kernel::New("CTPSC1", p)->value(2),
        1 + 20.0/3 - 5 + 15.0/16 - 1.0/12 - 5*std::log(2.0), 1e-14
    );
    // 1 - 7.5 - 1.25 + 45/16 - 6/32 + 7.5 log 2
    EXPECT_NEAR
    (
        rbfq::Kernel::New("CTPSC2a", p)->value(2),
        1 - 7.5 - 1.25 + 45.0/16 - 6.0/32 + 7.5*std::log(2.0), 1e-14
    );
    // 1 - 5 + 10 - 45/16 - 0.5 - 3.75 log 2
    EXPECT_NEAR
    (
        rbfq::Kernel::New("CTPSC2b", p)->value(2),
        1 - 5 + 10 - 45.0/16 - 0.5 - 3.75*std::log(2.0), 1e-14
    );
}


TEST(Kernel, ValueAtZero)
{
    const rbfq::KernelParameters p(3.0, 1.5);
    for (const std::string& n : allNames())
    {
        const double expected = n == "thinPlateSpline" ? 0 : 1;
        EXPECT_EQ(rbfq::Kernel::New(n, p)->value(0), expected) << n;
    }
}


TEST(Kernel, AgreesWithFormulaAndBatchedValues)
{
    const double eps = 1.7, rs = 2.3;
    const rbfq::KernelParameters p(eps, rs);
    std::vector<double> r;
    for (int i = 0; i <= 200; ++i)
    {
        r.push_back(0.0173*i);    // 0 .. 3.46, beyond rs
    }
    for (const std::string& n : allNames())
    {
        const std::unique_ptr<rbfq::Kernel> k = rbfq::Kernel::New(n, p);
        std::vector<double> phi(r.size());
        k->values(r.data(), phi.data(), static_cast<int>(r.size()));
        for (std::size_t i = 0; i < r.size(); ++i)
        {
            const double ref = reference(n, eps, rs, r[i]);
            EXPECT_NEAR(k->value(r[i]), ref, 1e-13*(1 + std::abs(ref)))
                << n << " r " << r[i];
            // The batched (vectorized) form against the scalar one
            EXPECT_NEAR(phi[i], k->value(r[i]), 1e-14*(1 + std::abs(ref)))
                << n << " r " << r[i];
        }
    }
}


TEST(Kernel, CompactKernelsVanishContinuouslyAtTheSupportRadius)
{
    const double rs = 2.5;
    const rbfq::KernelParameters p(1.0, rs);
    for (const std::string& n : compactNames)
    {
        const std::unique_ptr<rbfq::Kernel> k = rbfq::Kernel::New(n, p);
        EXPECT_TRUE(k->compact()) << n;
        EXPECT_EQ(k->supportRadius(), rs) << n;
        // Approaching from below: at least like (1 - xi)^2 (plus round-off
        // of the CTPS polynomials, which cancel to zero at xi = 1)
        for (double gap = 1e-2; gap > 1e-9; gap *= 0.1)
        {
            const double v = std::abs(k->value(rs*(1 - gap)));
            EXPECT_LT(v, 10*gap*gap + 1e-13) << n << " gap " << gap;
        }
        EXPECT_EQ(k->value(rs), 0) << n;
        EXPECT_EQ(k->value(rs*(1 + 1e-12)), 0) << n;
        EXPECT_EQ(k->value(10*rs), 0) << n;
    }
    for (const std::string& n : globalNames)
    {
        const std::unique_ptr<rbfq::Kernel> k = rbfq::Kernel::New(n, p);
        EXPECT_FALSE(k->compact()) << n;
        EXPECT_EQ(k->supportRadius(), std::numeric_limits<double>::infinity());
    }
}


TEST(Kernel, UnknownNameListsTheValidNames)
{
    try
    {
        rbfq::Kernel::New("WendlandC3", rbfq::KernelParameters());
        FAIL() << "no exception";
    }
    catch (const rbfq::InputError& e)
    {
        EXPECT_EQ(e.keyword(), "kernel");
        const std::string msg = e.what();
        EXPECT_NE(msg.find("WendlandC3"), std::string::npos) << msg;
        EXPECT_NE(msg.find("WendlandC2"), std::string::npos) << msg;
        EXPECT_NE(msg.find("inverseMultiquadric"), std::string::npos) << msg;
        EXPECT_EQ(e.choices(), rbfq::Kernel::names());
    }
    EXPECT_THROW(rbfq::Kernel::isCompact("nonsense"), rbfq::InputError);
}


TEST(Kernel, InvalidParameterNamesTheKeywordAndTheKernel)
{
    const double bad[] =
    {
        0, -1, std::numeric_limits<double>::infinity(),
        std::numeric_limits<double>::quiet_NaN()
    };
    for (const double b : bad)
    {
        for (const std::string& n : allNames())
        {
            if (n == "thinPlateSpline") continue;
            const bool compact = rbfq::Kernel::isCompact(n);
            const rbfq::KernelParameters p(compact ? 1 : b, compact ? b : 1);
            try
            {
                rbfq::Kernel::New(n, p);
                ADD_FAILURE() << n << " accepted " << b;
            }
            catch (const rbfq::InputError& e)
            {
                EXPECT_EQ
                (
                    e.keyword(),
                    compact ? "supportRadius" : "shapeParameter"
                ) << n;
                EXPECT_NE(std::string(e.what()).find(n), std::string::npos)
                    << e.what();
            }
        }
    }

    // Only the parameter a kernel uses is checked
    EXPECT_NO_THROW(rbfq::Kernel::New("Gaussian", rbfq::KernelParameters(1, -1)));
    EXPECT_NO_THROW(rbfq::Kernel::New("WendlandC2", rbfq::KernelParameters(-1, 1)));
    EXPECT_NO_THROW(rbfq::Kernel::New("thinPlateSpline", rbfq::KernelParameters(-1, -1)));
}


TEST(Kernel, Properties)
{
    for (const std::string& n : allNames())
    {
        const std::unique_ptr<rbfq::Kernel> k =
            rbfq::Kernel::New(n, rbfq::KernelParameters(3, 11));
        const bool cpd = (n == "multiquadric" || n == "thinPlateSpline");
        EXPECT_EQ(k->conditionallyPositiveDefinite(), cpd) << n;
        EXPECT_EQ(rbfq::Kernel::isCompact(n), k->compact()) << n;
        EXPECT_EQ(rbfq::Kernel::requiredParameter(n), k->parameterName());
        if (k->compact())
        {
            EXPECT_EQ(k->parameterName(), "supportRadius");
            EXPECT_EQ(k->parameterDescription(), "supportRadius 11");
        }
        else if (n == "thinPlateSpline")
        {
            EXPECT_EQ(k->parameterName(), "");
            EXPECT_EQ(k->parameterDescription(), "no parameter");
        }
        else
        {
            EXPECT_EQ(k->parameterName(), "shapeParameter");
            EXPECT_EQ(k->parameterDescription(), "shapeParameter 3");
        }
    }
}
