// Unit tests: rbfq::RbfInterpolator and its linear system solvers

#include "RbfInterpolator.H"
#include "DenseCholeskySolver.H"
#include "DenseIndefiniteSolver.H"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace
{

rbfq::PointArray randomCloud(int n, unsigned seed, double lo = 0, double hi = 1)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(lo, hi);
    rbfq::PointArray p(n, 3);
    for (int i = 0; i < n; ++i)
    {
        p.row(i) << u(gen), u(gen), u(gen);
    }
    return p;
}

std::shared_ptr<const rbfq::Kernel> kernel
(
    const std::string& name,
    double eps = 3,
    double rs = 1.5
)
{
    return std::shared_ptr<const rbfq::Kernel>
    (
        rbfq::Kernel::New(name, rbfq::KernelParameters(eps, rs))
    );
}

std::vector<std::string> positiveDefinite()
{
    std::vector<std::string> n;
    for (const std::string& k : rbfq::Kernel::names())
    {
        if (!kernel(k)->conditionallyPositiveDefinite())
        {
            n.push_back(k);
        }
    }
    return n;
}

//- A linear field a + B x
rbfq::PointArray linearField(const rbfq::PointArray& x)
{
    Eigen::Matrix3d b;
    b << 0.3, -1.2, 0.7,
         2.0, 0.1, -0.4,
         -0.5, 0.9, 1.1;
    const Eigen::RowVector3d a(0.25, -2.0, 1.5);
    rbfq::PointArray f = x*b.transpose();
    f.rowwise() += a;
    return f;
}

double maxRelativeError(const rbfq::PointArray& a, const rbfq::PointArray& b)
{
    return (a - b).cwiseAbs().maxCoeff()/b.cwiseAbs().maxCoeff();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Solvers  * * * * * * * * * * * * * * * * //

TEST(LinearSystemSolver, CholeskyKeepsTheMatrixForMultiply)
{
    const int n = 40;
    const Eigen::MatrixXd m = Eigen::MatrixXd::Random(n, n);
    const Eigen::MatrixXd a = m*m.transpose() + n*Eigen::MatrixXd::Identity(n, n);
    const Eigen::MatrixXd x = Eigen::MatrixXd::Random(n, 3);

    rbfq::DenseCholeskySolver chol;
    ASSERT_TRUE(chol.factorize(Eigen::MatrixXd(a)));
    EXPECT_EQ(chol.size(), n);
    Eigen::MatrixXd ax, y;
    chol.multiply(x, ax);
    EXPECT_LT((ax - a*x).norm(), 1e-12*(a*x).norm());
    chol.solve(a*x, y);
    EXPECT_LT((y - x).norm(), 1e-12*x.norm());
    EXPECT_GT(chol.rcond(), 0);

    rbfq::DenseIndefiniteSolver lu;
    ASSERT_TRUE(lu.factorize(Eigen::MatrixXd(a)));
    lu.solve(a*x, y);
    EXPECT_LT((y - x).norm(), 1e-12*x.norm());
    EXPECT_NEAR(lu.rcond(), chol.rcond(), 0.5*chol.rcond());
}


TEST(LinearSystemSolver, FailedCholeskyStillEstimatesTheCondition)
{
    Eigen::MatrixXd a(3, 3);
    a << 1, 2, 0,
         2, 1, 0,
         0, 0, 1;    // indefinite, well conditioned
    rbfq::DenseCholeskySolver chol;
    EXPECT_FALSE(chol.factorize(Eigen::MatrixXd(a)));
    EXPECT_FALSE(chol.succeeded());
    EXPECT_GT(chol.rcond(), 0.05);
}


// * * * * * * * * * * * * * * * * Options  * * * * * * * * * * * * * * * * //

TEST(RbfInterpolator, SolverNames)
{
    EXPECT_EQ(rbfq::RbfOptions::solverFromName("cholesky"), rbfq::RbfOptions::cholesky);
    EXPECT_EQ(rbfq::RbfOptions::solverName(rbfq::RbfOptions::indefinite), "indefinite");
    try
    {
        rbfq::RbfOptions::solverFromName("LU");
        FAIL();
    }
    catch (const rbfq::InputError& e)
    {
        EXPECT_EQ(e.keyword(), "solver");
        EXPECT_NE(std::string(e.what()).find("indefinite"), std::string::npos);
    }
}


// * * * * * * * * * * * * * * * Interpolation * * * * * * * * * * * * * * * //

TEST(RbfInterpolator, CholeskyReproducesCentreValuesForEveryPositiveDefiniteKernel)
{
    const rbfq::PointArray c = randomCloud(50, 11);
    const rbfq::PointArray d = randomCloud(50, 12, -1, 1);
    for (const std::string& name : positiveDefinite())
    {
        SCOPED_TRACE(name);
        rbfq::RbfInterpolator rbf(c, kernel(name), rbfq::RbfOptions());
        EXPECT_NE(rbf.solverName().find("Cholesky"), std::string::npos);
        EXPECT_GT(rbf.conditionEstimate(), 1);
        EXPECT_LT(rbf.conditionEstimate(), 1e12);
        rbf.fit(d);
        rbfq::PointArray out;
        rbf.evaluate(c, out);
        EXPECT_LT(maxRelativeError(out, d), 1e-10);
        EXPECT_LT(rbf.fitResidual(), 1e-12);
        // The single-point form agrees
        EXPECT_EQ(rbf.evaluate(rbfq::Vec3(c.row(7).transpose())), out.row(7).transpose());
    }
}


TEST(RbfInterpolator, PolynomialReproducesLinearFieldsEverywhere)
{
    const rbfq::PointArray c = randomCloud(60, 21);
    const rbfq::PointArray x = randomCloud(200, 22, -0.2, 1.2);
    const rbfq::PointArray d = linearField(c);
    const rbfq::PointArray expected = linearField(x);

    rbfq::RbfOptions opt;
    opt.polynomial = true;

    for (const std::string& name : rbfq::Kernel::names())
    {
        SCOPED_TRACE(name);
        rbfq::RbfInterpolator rbf(c, kernel(name), opt);
        const bool cpd = rbf.kernel().conditionallyPositiveDefinite();
        EXPECT_NE
        (
            rbf.solverName().find(cpd ? "LU" : "Schur"), std::string::npos
        ) << rbf.solverName();
        rbf.fit(d);
        rbfq::PointArray out;
        rbf.evaluate(c, out);
        EXPECT_LT(maxRelativeError(out, d), 1e-10);
        rbf.evaluate(x, out);
        EXPECT_LT(maxRelativeError(out, expected), 1e-8);
        EXPECT_LT(rbf.weights().cwiseAbs().maxCoeff(), 1e-6);
    }
}


TEST(RbfInterpolator, IndefiniteSolverAgreesWithCholesky)
{
    const rbfq::PointArray c = randomCloud(40, 31);
    const rbfq::PointArray d = randomCloud(40, 32, -1, 1);
    const rbfq::PointArray x = randomCloud(30, 33);
    for (const bool poly : {false, true})
    {
        rbfq::RbfOptions opt;
        opt.polynomial = poly;
        opt.solver = rbfq::RbfOptions::cholesky;
        rbfq::RbfInterpolator a(c, kernel("WendlandC2"), opt);
        opt.solver = rbfq::RbfOptions::indefinite;
        rbfq::RbfInterpolator b(c, kernel("WendlandC2"), opt);
        EXPECT_NE(b.solverName().find("LU"), std::string::npos);
        a.fit(d);
        b.fit(d);
        rbfq::PointArray fa, fb;
        a.evaluate(x, fa);
        b.evaluate(x, fb);
        EXPECT_LT(maxRelativeError(fa, fb), 1e-10);
    }
}


TEST(RbfInterpolator, TwoDimensionalCaseWithoutTheEmptyDirection)
{
    rbfq::PointArray c = randomCloud(50, 41, -2, 2);
    c.col(2).setConstant(0.5);
    rbfq::PointArray x = randomCloud(100, 42, -2, 2);
    x.col(2).setConstant(0.5);
    rbfq::PointArray d = linearField(c);
    d.col(2).setZero();
    rbfq::PointArray expected = linearField(x);
    expected.col(2).setZero();

    rbfq::RbfOptions opt;
    opt.polynomial = true;

    // z on: the polynomial is not determined by points of constant z
    try
    {
        rbfq::RbfInterpolator rbf(c, kernel("WendlandC2", 1, 5), opt);
        FAIL() << "no exception";
    }
    catch (const rbfq::InputError& e)
    {
        EXPECT_EQ(e.keyword(), "polynomialDirections");
    }

    opt.polynomialDirections[2] = false;
    for (const std::string& name : std::vector<std::string>{"WendlandC2", "thinPlateSpline", "multiquadric"})
    {
        SCOPED_TRACE(name);
        rbfq::RbfInterpolator rbf(c, kernel(name, 1, 5), opt);
        rbf.fit(d);
        rbfq::PointArray out;
        rbf.evaluate(x, out);
        EXPECT_LT(maxRelativeError(out, expected), 1e-8);
        EXPECT_LT(out.col(2).cwiseAbs().maxCoeff(), 1e-12);
    }
}


TEST(RbfInterpolator, IllConditionedSystemIsRefusedWithRemedies)
{
    const rbfq::PointArray c = randomCloud(300, 51);
    try
    {
        rbfq::RbfInterpolator rbf(c, kernel("inverseQuadratic", 1e-3));
        FAIL() << "no exception";
    }
    catch (const rbfq::NumericalError& e)
    {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("inverseQuadratic"), std::string::npos) << msg;
        EXPECT_NE(msg.find("shapeParameter 0.001"), std::string::npos) << msg;
        EXPECT_NE(msg.find("condition"), std::string::npos) << msg;
        EXPECT_NE(msg.find("300 centres"), std::string::npos) << msg;
        EXPECT_NE(msg.find("WendlandC2"), std::string::npos) << msg;
        EXPECT_NE(msg.find("regularization"), std::string::npos) << msg;
    }

    // A Gaussian of shape 1 on a domain 24 wide, closely spaced centres
    // (the leaf-like case): also refused
    rbfq::PointArray leaf = randomCloud(400, 52, -12, 12);
    leaf.topRows(200) = randomCloud(200, 53, -1, 1);
    leaf.topRows(200).col(2) *= 0.01;
    EXPECT_THROW
    (
        rbfq::RbfInterpolator(leaf, kernel("inverseMultiquadric", 1)),
        rbfq::NumericalError
    );

    // Regularization makes it solvable, but no longer exact
    rbfq::RbfOptions opt;
    opt.regularization = 1e-8;
    rbfq::RbfInterpolator rbf(c, kernel("inverseQuadratic", 1e-3), opt);
    EXPECT_LT(rbf.conditionEstimate(), 1e12);
    const rbfq::PointArray d = randomCloud(300, 54, -1, 1);
    EXPECT_NO_THROW(rbf.fit(d));
    EXPECT_GT(rbf.fitResidual(), 1e-10);
    EXPECT_LT(rbf.fitResidual(), 1);

    // Raising maxConditionNumber is the other knowing choice
    opt.regularization = 0;
    opt.maxConditionNumber = 1e300;
    try
    {
        rbfq::RbfInterpolator r2(c, kernel("inverseQuadratic", 1e-3), opt);
        r2.fit(d);    // may or may not be trusted, but never garbage
        EXPECT_LT(r2.fitResidual(), 1e-6);
    }
    catch (const rbfq::NumericalError&)
    {}
}


TEST(RbfInterpolator, ConditionallyPositiveDefiniteKernelsNeedThePolynomial)
{
    const rbfq::PointArray c = randomCloud(20, 61);
    for (const std::string& name : std::vector<std::string>{"multiquadric", "thinPlateSpline"})
    {
        try
        {
            rbfq::RbfInterpolator rbf(c, kernel(name), rbfq::RbfOptions());
            FAIL() << name;
        }
        catch (const rbfq::InputError& e)
        {
            EXPECT_EQ(e.keyword(), "polynomial");
            EXPECT_NE(std::string(e.what()).find(name), std::string::npos);
        }
        rbfq::RbfOptions opt;
        opt.polynomial = true;
        opt.solver = rbfq::RbfOptions::cholesky;
        try
        {
            rbfq::RbfInterpolator rbf(c, kernel(name), opt);
            FAIL() << name;
        }
        catch (const rbfq::InputError& e)
        {
            EXPECT_EQ(e.keyword(), "solver");
        }
    }
}


TEST(RbfInterpolator, DuplicateCentresAreNamed)
{
    rbfq::PointArray c = randomCloud(20, 71);
    c.row(7) = c.row(3);
    c(7, 0) += 1e-15;
    try
    {
        rbfq::RbfInterpolator rbf(c, kernel("WendlandC2"));
        FAIL() << "no exception";
    }
    catch (const rbfq::NumericalError& e)
    {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("centres 3 and 7"), std::string::npos) << msg;
    }
}


TEST(RbfInterpolator, FitChecksItsInput)
{
    const rbfq::PointArray c = randomCloud(20, 81);
    rbfq::RbfInterpolator rbf(c, kernel("Gaussian"));
    // Zero before the first fit
    EXPECT_EQ(rbf.evaluate(rbfq::Vec3(0.5, 0.5, 0.5)), rbfq::Vec3::Zero());
    EXPECT_THROW(rbf.fit(rbfq::PointArray::Zero(19, 3)), rbfq::InputError);
    rbfq::PointArray d = rbfq::PointArray::Zero(20, 3);
    d(4, 1) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(rbf.fit(d), rbfq::NumericalError);
    // Zero values are fine
    EXPECT_NO_THROW(rbf.fit(rbfq::PointArray::Zero(20, 3)));
    EXPECT_EQ(rbf.nCentres(), 20);
    EXPECT_EQ(rbf.centres(), c);
    EXPECT_EQ(rbf.kernel().name(), "Gaussian");
}


TEST(RbfInterpolator, TreeEvaluationEqualsTheLoopOverAllCentres)
{
    const rbfq::PointArray c = randomCloud(1500, 91);
    const rbfq::PointArray d = randomCloud(1500, 92, -1, 1);
    const rbfq::PointArray x = randomCloud(500, 93, -0.1, 1.1);

    for (const std::string& name : std::vector<std::string>{"WendlandC2", "CTPSC1"})
    {
        SCOPED_TRACE(name);
        rbfq::RbfOptions opt;
        opt.polynomial = true;
        rbfq::RbfInterpolator fast(c, kernel(name, 1, 0.25), opt);
        EXPECT_TRUE(fast.usesTree());
        opt.evaluation = rbfq::RbfOptions::directEvaluation;
        rbfq::RbfInterpolator slow(c, kernel(name, 1, 0.25), opt);
        EXPECT_FALSE(slow.usesTree());

        fast.fit(d);
        slow.fit(d);
        rbfq::PointArray ff, fs;
        fast.evaluate(x, ff);
        slow.evaluate(x, fs);
        EXPECT_LT(maxRelativeError(ff, fs), 1e-12);
        fast.evaluate(c, ff);
        EXPECT_LT(maxRelativeError(ff, d), 1e-10);
    }

    // A large support: the loop is chosen
    rbfq::RbfInterpolator wide(c, kernel("WendlandC2", 1, 1.5));
    EXPECT_FALSE(wide.usesTree());
    // Forcing the tree for a global kernel is an input error
    rbfq::RbfOptions opt;
    opt.evaluation = rbfq::RbfOptions::treeEvaluation;
    EXPECT_THROW(rbfq::RbfInterpolator(c, kernel("Gaussian"), opt), rbfq::InputError);
}
