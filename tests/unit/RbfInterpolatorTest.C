// Unit tests: rbfq::RbfInterpolator and its linear system solvers

#include "RbfInterpolator.H"
#include "DenseCholeskySolver.H"
#include "DenseIndefiniteSolver.H"

#include "randomCloud.H"

#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace
{

using rbfqTest::randomCloud;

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
}


TEST(RbfInterpolator, UntrustworthyFitIsRefusedAndThePreviousFitKept)
{
    // Raising maxConditionNumber lets a hopeless system through: the LU
    // factorization of inverseQuadratic with shapeParameter 1e-3 on 300
    // centres succeeds (condition estimate about 1e20), but no solve in
    // double precision fits random values with it (relative residual about
    // 1e5, iterative refinement cannot help beyond 1e16).  fit() must refuse
    // them with NumericalError, not return garbage, and keep the last fit.
    const rbfq::PointArray c = randomCloud(300, 51);
    rbfq::RbfOptions opt;
    opt.solver = rbfq::RbfOptions::indefinite;
    opt.maxConditionNumber = 1e300;
    rbfq::RbfInterpolator rbf(c, kernel("inverseQuadratic", 1e-3), opt);
    EXPECT_GT(rbf.conditionEstimate(), 1e17);

    // The last fit: zero values (fitted exactly, by zero weights)
    rbf.fit(rbfq::PointArray::Zero(300, 3));
    rbfq::PointArray before;
    rbf.evaluate(c, before);
    EXPECT_EQ(before, rbfq::PointArray::Zero(300, 3));

    const rbfq::PointArray d = randomCloud(300, 54, -1, 1);
    try
    {
        rbf.fit(d);
        FAIL() << "garbage accepted";
    }
    catch (const rbfq::NumericalError& e)
    {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("untrustworthy"), std::string::npos) << msg;
        EXPECT_NE(msg.find("inverseQuadratic"), std::string::npos) << msg;
    }
    rbfq::PointArray after;
    rbf.evaluate(c, after);
    EXPECT_EQ(after, before);
    EXPECT_LT(rbf.fitResidual(), 1e-6);
}


TEST(RbfInterpolator, RegularizedFitResidualIsTheMisfitAtTheCentres)
{
    // fitResidual() against the misfit measured by evaluating the
    // interpolant at the centres: with regularization the interpolant
    // smooths (a misfit well above round-off), without it it is exact
    const rbfq::PointArray c = randomCloud(200, 55);
    const rbfq::PointArray d = randomCloud(200, 56, -1, 1);
    for (const double reg : {0.0, 1e-6, 1e-3})
    {
        SCOPED_TRACE(reg);
        rbfq::RbfOptions opt;
        opt.regularization = reg;
        rbfq::RbfInterpolator rbf(c, kernel("Gaussian", 3), opt);
        rbf.fit(d);
        rbfq::PointArray out;
        rbf.evaluate(c, out);
        const double misfit = (out - d).norm()/d.norm();
        if (reg > 0)
        {
            EXPECT_GT(misfit, 1e-8);
            EXPECT_NEAR(rbf.fitResidual(), misfit, 1e-6*misfit);
        }
        else
        {
            EXPECT_LT(misfit, 1e-10);
            EXPECT_LT(rbf.fitResidual(), 1e-10);
        }
    }
}


TEST(RbfInterpolator, NearlyFlatCentresRefuseTheThreeDimensionalPolynomial)
{
    // Centres 1e-6 thick in z: P has full rank (its singular values differ
    // by about 1e-6, within the rank check), but the polynomial's part of
    // the system, the Schur complement P^T Phi^-1 P, is conditioned about
    // 1e12, above maxConditionNumber 1e10 (Phi itself about 1e3): refused,
    // naming the remedy, as the LU of the whole system refuses it; 1e-4
    // thick is accepted by both, and so is the 2D polynomial
    const rbfq::PointArray c = randomCloud(200, 61, -1, 1);
    rbfq::RbfOptions opt;
    opt.polynomial = true;
    opt.maxConditionNumber = 1e10;
    for (const double thickness : {1e-6, 1e-4})
    {
        SCOPED_TRACE(thickness);
        rbfq::PointArray ct(c);
        ct.col(2) *= thickness;
        for (const auto solver : {rbfq::RbfOptions::cholesky, rbfq::RbfOptions::indefinite})
        {
            opt.solver = solver;
            opt.polynomialDirections[2] = true;
            if (thickness < 1e-5)
            {
                try
                {
                    rbfq::RbfInterpolator rbf(ct, kernel("WendlandC2", 1, 0.3), opt);
                    FAIL() << "accepted, condition estimate " << rbf.conditionEstimate();
                }
                catch (const rbfq::NumericalError& e)
                {
                    const std::string msg = e.what();
                    EXPECT_NE
                    (
                        msg.find
                        (
                            solver == rbfq::RbfOptions::cholesky
                          ? "polynomialDirections" : "ill-conditioned"
                        ),
                        std::string::npos
                    ) << msg;
                }
            }
            else
            {
                rbfq::RbfInterpolator rbf(ct, kernel("WendlandC2", 1, 0.3), opt);
                rbf.fit(linearField(ct));
                rbfq::PointArray out;
                rbf.evaluate(ct, out);
                EXPECT_LT(maxRelativeError(out, linearField(ct)), 1e-8);
            }
            opt.polynomialDirections[2] = false;
            EXPECT_NO_THROW(rbfq::RbfInterpolator(ct, kernel("WendlandC2", 1, 0.3), opt));
        }
    }
}


namespace
{

//- A kernel that counts its evaluations (forwarding to a library kernel)
class CountingKernel
:
    public rbfq::Kernel
{
    std::unique_ptr<rbfq::Kernel> k_;

public:

    mutable long evaluations;

    explicit CountingKernel(std::unique_ptr<rbfq::Kernel> k)
    :
        rbfq::Kernel(k->supportRadius()),
        k_(std::move(k)),
        evaluations(0)
    {}

    double value(double r) const override
    {
        ++evaluations;
        return k_->value(r);
    }

    void values(const double* r, double* phi, int n) const override
    {
        evaluations += n;
        k_->values(r, phi, n);
    }

    bool compact() const override { return k_->compact(); }

    bool conditionallyPositiveDefinite() const override
    {
        return k_->conditionallyPositiveDefinite();
    }

    std::string name() const override { return k_->name(); }

    std::string parameterName() const override { return k_->parameterName(); }

    double parameter() const override { return k_->parameter(); }
};

} // End anonymous namespace


TEST(RbfInterpolator, FitNeitherReassemblesNorRefactorizes)
{
    // The system is assembled and factorized once, in the constructor
    // (N^2 kernel values); every fit() reuses the factorization: not one
    // kernel value.  Through the Schur complement, the LU, and without the
    // polynomial; the fits are still exact.
    const int n = 80;
    const rbfq::PointArray c = randomCloud(n, 57);
    for (const bool poly : {false, true})
    {
        for (const auto solver : {rbfq::RbfOptions::cholesky, rbfq::RbfOptions::indefinite})
        {
            SCOPED_TRACE(std::string(poly ? "polynomial " : "") + rbfq::RbfOptions::solverName(solver));
            const std::shared_ptr<CountingKernel> k
            (
                new CountingKernel
                (
                    rbfq::Kernel::New("WendlandC2", rbfq::KernelParameters(1, 1.5))
                )
            );
            rbfq::RbfOptions opt;
            opt.polynomial = poly;
            opt.solver = solver;
            rbfq::RbfInterpolator rbf(c, k, opt);
            EXPECT_GE(k->evaluations, long(n)*n);
            for (unsigned seed = 58; seed < 61; ++seed)
            {
                const rbfq::PointArray d = randomCloud(n, seed, -1, 1);
                const long before = k->evaluations;
                rbf.fit(d);
                EXPECT_EQ(k->evaluations, before);
                rbfq::PointArray out;
                rbf.evaluate(c, out);
                EXPECT_LT(maxRelativeError(out, d), 1e-10);
            }
        }
    }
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


TEST(LinearSystemSolver, SingularMatrixGivesAZeroConditionNotATrap)
{
    // Two equal rows: Cholesky fails and LU has an exactly zero pivot;
    // the estimate must not divide by it (OpenFOAM traps FPEs)
    Eigen::MatrixXd a(3, 3);
    a << 1, 1, 0,
         1, 1, 0,
         0, 0, 1;
    rbfq::DenseCholeskySolver chol;
    EXPECT_FALSE(chol.factorize(Eigen::MatrixXd(a)));
    EXPECT_EQ(chol.rcond(), 0);
}


// * * * * * * * * * * * * * * Distance scaling  * * * * * * * * * * * * * * //

TEST(RbfInterpolator, DistanceScalingReproducesCentresAndEqualsScaledCoordinates)
{
    const rbfq::PointArray c = randomCloud(400, 101);
    const rbfq::PointArray d = randomCloud(400, 102, -1, 1);
    const rbfq::PointArray x = randomCloud(300, 103, -0.1, 1.1);

    for (const bool tree : {false, true})
    {
        SCOPED_TRACE(tree ? "tree" : "loop");
        rbfq::RbfOptions opt;
        opt.polynomial = true;
        opt.evaluation =
            tree
          ? rbfq::RbfOptions::treeEvaluation
          : rbfq::RbfOptions::directEvaluation;
        opt.distanceScale[0] = 1;
        opt.distanceScale[1] = 0.2;
        opt.distanceScale[2] = 3;
        ASSERT_TRUE(opt.anisotropic());
        rbfq::RbfInterpolator scaled(c, kernel("WendlandC2", 1, 0.6), opt);
        scaled.fit(d);

        // The centre values exactly, at the unscaled centres
        rbfq::PointArray out;
        scaled.evaluate(c, out);
        EXPECT_LT(maxRelativeError(out, d), 1e-10);

        // The same as the isotropic interpolation of the scaled positions,
        // by every evaluation path
        rbfq::RbfOptions iso(opt);
        iso.distanceScale[0] = iso.distanceScale[1] = iso.distanceScale[2] = 1;
        rbfq::RbfInterpolator plain
        (
            opt.scaled(c), kernel("WendlandC2", 1, 0.6), iso
        );
        plain.fit(d);
        rbfq::PointArray ref;
        plain.evaluate(opt.scaled(x), ref);
        scaled.evaluate(x, out);
        EXPECT_LT(maxRelativeError(out, ref), 1e-12);
        scaled.setEvaluationPoints(x);
        scaled.evaluateAtPoints(out);
        EXPECT_LT(maxRelativeError(out, ref), 1e-12);
        const rbfq::Vec3 one(scaled.evaluate(rbfq::Vec3(x.row(5).transpose())));
        EXPECT_LT((one - ref.row(5).transpose()).norm(), 1e-12);
    }
}


TEST(RbfInterpolator, SmallDistanceFactorSpreadsTheMotionAlongItsDirection)
{
    // A wall at x = 0 moving by 1 and one at x = 1 fixed, both spanning
    // y in [0, 1] on the boundary only (x = 0 from y 0 to 0.3, so most of
    // the column x = 0.2 is far from the moving centres in y).  With y
    // distances scaled by 0.05 the motion is nearly constant along y.
    rbfq::PointArray c(62, 3);
    rbfq::PointArray d(62, 3);
    for (int i = 0; i < 31; ++i)
    {
        const double y = 0.01*i;
        c.row(i) << 0, y, 0;
        d.row(i) << 1, 0, 0;
        c.row(31 + i) << 1, y/0.3, 0;
        d.row(31 + i) << 0, 0, 0;
    }
    auto spread = [&](double fy)
    {
        // (no polynomial: 1 - x alone would fit both walls)
        rbfq::RbfOptions opt;
        opt.distanceScale[1] = fy;
        rbfq::RbfInterpolator rbf(c, kernel("WendlandC2", 1, 2), opt);
        rbf.fit(d);
        const double low = rbf.evaluate(rbfq::Vec3(0.2, 0.1, 0))[0];
        const double high = rbf.evaluate(rbfq::Vec3(0.2, 0.9, 0))[0];
        return std::abs(low - high);
    };
    const double isotropic = spread(1);
    const double directional = spread(0.05);
    EXPECT_GT(isotropic, 0.05);
    EXPECT_LT(directional, 0.2*isotropic);
}


TEST(RbfInterpolator, LinearSplineInterpolatesPiecewiseLinearlyAlongALine)
{
    // Centres on the x axis with arbitrary values: between two neighbours
    // the interpolant is the straight line through their values
    const std::vector<double> xs{-7.5, -7, -5, -3.5, -1, 0};
    const std::vector<double> vs{0, 3, 3, 3, 0.4, 0};
    rbfq::PointArray c(xs.size(), 3), d(xs.size(), 3);
    for (std::size_t i = 0; i < xs.size(); ++i)
    {
        c.row(i) << xs[i], 0, 0;
        d.row(i) << vs[i], -vs[i], 0;
    }
    rbfq::RbfOptions opt;
    opt.polynomial = true;
    opt.polynomialDirections[1] = opt.polynomialDirections[2] = false;
    rbfq::RbfInterpolator rbf(c, kernel("linearSpline"), opt);
    EXPECT_EQ(rbf.kernel().parameterName(), "");
    rbf.fit(d);
    for (std::size_t i = 0; i + 1 < xs.size(); ++i)
    {
        for (const double t : {0.0, 0.25, 0.5, 0.9, 1.0})
        {
            const double x = (1 - t)*xs[i] + t*xs[i + 1];
            const double v = (1 - t)*vs[i] + t*vs[i + 1];
            const rbfq::Vec3 f(rbf.evaluate(rbfq::Vec3(x, 0, 0)));
            EXPECT_NEAR(f[0], v, 1e-12) << x;
            EXPECT_NEAR(f[1], -v, 1e-12) << x;
        }
    }
    // A smooth kernel through the same data overshoots the slope
    rbfq::RbfInterpolator smooth(c, kernel("WendlandC2", 1, 3.5), opt);
    smooth.fit(d);
    const double slope =
        (smooth.evaluate(rbfq::Vec3(-2.5, 0, 0))[0]
       - smooth.evaluate(rbfq::Vec3(-2.4, 0, 0))[0])/0.1;
    EXPECT_GT(std::abs(slope), 1.04*2.6/2.5);
}


TEST(RbfInterpolator, NonPositiveDistanceFactorIsNamed)
{
    const rbfq::PointArray c = randomCloud(20, 111);
    for (const double f : {0.0, -1.0, std::numeric_limits<double>::infinity()})
    {
        rbfq::RbfOptions opt;
        opt.distanceScale[2] = f;
        try
        {
            rbfq::RbfInterpolator rbf(c, kernel("WendlandC2"), opt);
            FAIL() << f;
        }
        catch (const rbfq::InputError& e)
        {
            EXPECT_EQ(e.keyword(), "distanceScaling");
        }
    }
}


TEST(RbfInterpolator, StoredEvaluationEqualsTheLoopAndIgnoresThePointOrder)
{
    // Centres with a wide support: the kernel values at the points are
    // stored once (setEvaluationPoints) when they fit in
    // evaluationCacheMiB; otherwise computed on the fly each time
    const rbfq::PointArray c = randomCloud(150, 101);
    const rbfq::PointArray x = randomCloud(1000, 103, -0.2, 1.2);

    for (const bool polynomial : {false, true})
    {
        for (const std::string& name :
            std::vector<std::string>{"WendlandC2", "CTPSC1"})
        {
            SCOPED_TRACE(name + (polynomial ? " + polynomial" : ""));
            rbfq::RbfOptions opt;
            opt.polynomial = polynomial;
            rbfq::RbfInterpolator rbf(c, kernel(name, 1, 1.5), opt);
            EXPECT_FALSE(rbf.usesTree());
            EXPECT_FALSE(rbf.cachedEvaluation());
            rbf.setEvaluationPoints(x);
            EXPECT_TRUE(rbf.cachedEvaluation());

            // Six columns (a twist) and three (a displacement)
            Eigen::MatrixXd v(c.rows(), 6);
            v.leftCols(3) = linearField(c);
            v.rightCols(3) = randomCloud(int(c.rows()), 102, -1, 1);
            rbf.fitColumns(v);
            rbfq::RowMatrix stored, loop;
            rbf.evaluateAtPoints(stored);
            rbf.evaluate(x, loop);
            ASSERT_EQ(stored.rows(), x.rows());
            ASSERT_EQ(stored.cols(), 6);
            EXPECT_LT
            (
                (stored - loop).cwiseAbs().maxCoeff()
               /loop.cwiseAbs().maxCoeff(),
                1e-12
            );

            rbf.fit(randomCloud(int(c.rows()), 104, -1, 1));
            rbfq::PointArray s3, l3;
            rbf.evaluateAtPoints(s3);
            rbf.evaluate(x, l3);
            EXPECT_LT(maxRelativeError(s3, l3), 1e-12);

            // A point's value does not depend on where it is in the list
            // (as on another processor): the same, to the last bit, for
            // the points in reverse order from the 300th
            const int m = int(x.rows()) - 300;
            rbfq::PointArray y(m, 3);
            for (int i = 0; i < m; ++i)
            {
                y.row(i) = x.row(x.rows() - 1 - i);
            }
            rbf.setEvaluationPoints(y);
            rbfq::PointArray sy;
            rbf.evaluateAtPoints(sy);
            for (int i = 0; i < m; ++i)
            {
                ASSERT_EQ(sy.row(i), s3.row(x.rows() - 1 - i)) << "point " << i;
            }
        }
    }

    // 400 centres at 1000 points (4 blocks of 256, 0.78 MiB each): all
    // stored under the default limit; under 3 MiB the first 3 blocks,
    // the 4th computed each time, with the same values to the last bit
    // (in either kind of evaluation); under 0.5 MiB none, and the loop's
    // values to the last bit
    const rbfq::PointArray many = randomCloud(400, 105);
    const rbfq::PointArray data = randomCloud(400, 106, -1, 1);
    rbfq::PointArray lb, sAll;
    rbfq::RowMatrix rAll;
    {
        rbfq::RbfInterpolator big(many, kernel("WendlandC2", 1, 1.5));
        big.setEvaluationPoints(x);
        EXPECT_TRUE(big.cachedEvaluation());
        EXPECT_EQ(big.storedEvaluationPoints(), x.rows());
        big.fit(data);
        big.evaluateAtPoints(sAll);
        big.evaluateAtPoints(100, 800, rAll);
        big.evaluate(x, lb);
        EXPECT_LT(maxRelativeError(sAll, lb), 1e-12);
    }
    {
        rbfq::RbfOptions opt;
        opt.evaluationCacheMiB = 3.0;
        rbfq::RbfInterpolator big(many, kernel("WendlandC2", 1, 1.5), opt);
        big.setEvaluationPoints(x);
        EXPECT_TRUE(big.cachedEvaluation());
        EXPECT_EQ(big.storedEvaluationPoints(), 768);
        big.fit(data);
        rbfq::PointArray sb;
        big.evaluateAtPoints(sb);
        EXPECT_EQ(sb, sAll);
        // points 100 to 899: across the last stored block and the
        // computed one
        rbfq::RowMatrix rb;
        big.evaluateAtPoints(100, 800, rb);
        EXPECT_EQ(rb, rAll);
    }
    for (const double mib : {0.5, 0.0})
    {
        SCOPED_TRACE("evaluationCacheMiB " + std::to_string(mib));
        rbfq::RbfOptions opt;
        opt.evaluationCacheMiB = mib;
        rbfq::RbfInterpolator big(many, kernel("WendlandC2", 1, 1.5), opt);
        big.setEvaluationPoints(x);
        EXPECT_FALSE(big.cachedEvaluation());
        EXPECT_EQ(big.storedEvaluationPoints(), 0);
        big.fit(data);
        rbfq::PointArray sb;
        big.evaluateAtPoints(sb);
        EXPECT_EQ(sb, lb);
    }
    {
        // Just enough
        rbfq::RbfOptions opt;
        opt.evaluationCacheMiB = 1024.0*400*8/(1024*1024);
        rbfq::RbfInterpolator big(many, kernel("WendlandC2", 1, 1.5), opt);
        big.setEvaluationPoints(x);
        EXPECT_TRUE(big.cachedEvaluation());
    }
}
