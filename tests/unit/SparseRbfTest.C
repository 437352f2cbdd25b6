// Unit tests: the sparse path of RbfInterpolator (compact kernels with a
// small support: sparse Cholesky, evaluation stencils built once) against
// the dense one, the obviously right reference

#include "RbfInterpolator.H"
#include "SparseCholeskySolver.H"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <memory>
#include <random>

namespace
{

// Centres on the surfaces of two spheres, points between them
void cloud(int n, rbfq::PointArray& centres, rbfq::PointArray& points)
{
    std::mt19937 gen(13);
    std::normal_distribution<double> g(0, 1);
    std::uniform_real_distribution<double> u(1.2, 4.5);
    centres.resize(n, 3);
    for (int i = 0; i < n; ++i)
    {
        rbfq::Vec3 x(g(gen), g(gen), g(gen));
        centres.row(i) = ((i % 3 ? 5.0 : 1.0)*x.normalized()).transpose();
    }
    points.resize(300, 3);
    for (int i = 0; i < points.rows(); ++i)
    {
        rbfq::Vec3 x(g(gen), g(gen), g(gen));
        points.row(i) = (u(gen)*x.normalized()).transpose();
    }
}

std::shared_ptr<const rbfq::Kernel> wendland(double rs)
{
    return std::shared_ptr<const rbfq::Kernel>
    (
        rbfq::Kernel::New("WendlandC2", rbfq::KernelParameters(1, rs))
    );
}

} // End anonymous namespace


TEST(SparseRbf, SameInterpolantAsDense)
{
    rbfq::PointArray centres, points;
    cloud(600, centres, points);
    rbfq::PointArray values(centres.rows(), 3);
    for (int i = 0; i < centres.rows(); ++i)
    {
        const rbfq::Vec3 c(centres.row(i).transpose());
        values.row(i) << std::sin(c[0]), c[1]*c[2], std::cos(c[2]);
    }
    for (bool poly : {false, true})
    {
        rbfq::RbfOptions dense, sparse;
        dense.storage = rbfq::RbfOptions::denseStorage;
        dense.evaluation = rbfq::RbfOptions::directEvaluation;
        sparse.storage = rbfq::RbfOptions::sparseStorage;
        sparse.evaluation = rbfq::RbfOptions::treeEvaluation;
        dense.polynomial = sparse.polynomial = poly;
        rbfq::RbfInterpolator a(centres, wendland(1.5), dense);
        rbfq::RbfInterpolator b(centres, wendland(1.5), sparse);
        EXPECT_FALSE(a.sparse());
        EXPECT_TRUE(b.sparse());
        EXPECT_EQ(b.solverName().find("sparse") == std::string::npos, false);
        a.fit(values);
        b.fit(values);
        b.setEvaluationPoints(points);
        rbfq::PointArray ya, yb, yc;
        a.evaluate(points, ya);
        b.evaluateAtPoints(yb);
        b.evaluate(points, yc);     // tree search on the fly
        EXPECT_LT((ya - yb).cwiseAbs().maxCoeff(), 1e-9) << poly;
        EXPECT_LT((yb - yc).cwiseAbs().maxCoeff(), 1e-13) << poly;
        // exact at the centres
        rbfq::PointArray atCentres;
        b.evaluate(centres, atCentres);
        EXPECT_LT((atCentres - values).cwiseAbs().maxCoeff(), 1e-10) << poly;
        // condition estimates of the same order (1-norm against 2-norm)
        EXPECT_GT(b.conditionEstimate(), 1);
        EXPECT_LT(b.conditionEstimate(), 10*a.conditionEstimate());
    }
}


TEST(SparseRbf, AutomaticChoiceAndStorage)
{
    rbfq::PointArray centres, points;
    cloud(600, centres, points);
    // support small against the spread (diagonal about 17): sparse
    rbfq::RbfInterpolator small(centres, wendland(1.5));
    EXPECT_TRUE(small.sparse());
    EXPECT_TRUE(small.usesTree());
    // support about the domain: dense
    rbfq::RbfInterpolator large(centres, wendland(12));
    EXPECT_FALSE(large.sparse());
}


TEST(SparseRbf, SolverAgainstDenseSolve)
{
    // The solver alone: a random sparse SPD matrix, solve and multiply
    const int n = 50;
    std::mt19937 gen(2);
    std::uniform_real_distribution<double> u(-1, 1);
    Eigen::MatrixXd a(Eigen::MatrixXd::Zero(n, n));
    for (int i = 0; i < n; ++i)
    {
        a(i, i) = 4;
        if (i + 1 < n) a(i, i + 1) = a(i + 1, i) = u(gen);
    }
    const Eigen::MatrixXd b(Eigen::MatrixXd::Random(n, 3));
    const Eigen::MatrixXd xRef(a.llt().solve(b));
    rbfq::SparseCholeskySolver s;
    Eigen::MatrixXd copy(a);
    ASSERT_TRUE(s.factorize(std::move(copy)));
    Eigen::MatrixXd x, ax;
    s.solve(b, x);
    s.multiply(x, ax);
    EXPECT_LT((x - xRef).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((ax - b).cwiseAbs().maxCoeff(), 1e-12);
    // 2-norm condition: eigenvalues of the tridiagonal lie in [2, 6]
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(a);
    const double exact = es.eigenvalues().maxCoeff()/es.eigenvalues().minCoeff();
    EXPECT_NEAR(1/s.rcond(), exact, 0.05*exact);
}


TEST(SparseRbf, OneSolvePerFit)
{
    // A well-conditioned system needs no refinement
    rbfq::PointArray centres, points;
    cloud(300, centres, points);
    rbfq::RbfInterpolator rbf(centres, wendland(1.5));
    rbfq::PointArray values(rbfq::PointArray::Ones(centres.rows(), 3));
    rbf.fit(values);
    EXPECT_EQ(rbf.refinements(), 0);
    EXPECT_LT(rbf.fitResidual(), 1e-10);
}

// ************************************************************************* //


TEST(SparseRbf, OneSolvePerFitWithThePolynomial)
{
    // Dense Cholesky with the Schur complement of the polynomial: a
    // well-conditioned fit needs one solve, no refinement (a Schur update
    // left out would be repaired by refinement: this is what shows it)
    rbfq::PointArray centres, points;
    cloud(200, centres, points);
    rbfq::RbfOptions o;
    o.polynomial = true;
    o.storage = rbfq::RbfOptions::denseStorage;
    rbfq::RbfInterpolator rbf(centres, wendland(4), o);
    rbfq::PointArray values(centres.rows(), 3);
    for (int i = 0; i < centres.rows(); ++i)
    {
        const rbfq::Vec3 c(centres.row(i).transpose());
        values.row(i) << 1 + c[0], c[1]*c[1], std::sin(c[2]);
    }
    rbf.fit(values);
    EXPECT_EQ(rbf.refinements(), 0);
    EXPECT_LT(rbf.fitResidual(), 1e-10);
    // the polynomial side conditions: sum w = 0, sum w c = 0
    const Eigen::MatrixXd& w = rbf.weights();
    EXPECT_LT(w.colwise().sum().cwiseAbs().maxCoeff(), 1e-9*w.cwiseAbs().maxCoeff()*centres.rows());
    const Eigen::MatrixXd wc = w.transpose()*Eigen::MatrixXd(centres);
    EXPECT_LT(wc.cwiseAbs().maxCoeff(), 1e-9*w.cwiseAbs().maxCoeff()*centres.rows()*5);
}
