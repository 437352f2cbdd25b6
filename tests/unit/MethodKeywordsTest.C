// Unit tests: each motion method reads and checks its own keywords, which
// its registration declares (rbfq::MotionMethod::keywords), also a method
// registered outside the library

#include "MeshMotion.H"
#include "RbfMethod.H"
#include "HybridMethod.H"
#include "RigidMotionRbfMethod.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>

namespace
{

//- Keywords from a map of strings (as a dictionary would give them)
class MapKeywords
:
    public rbfq::KeywordSource
{
public:

    std::map<std::string, std::string> entries;

    bool found(const std::string& k) const { return entries.count(k) != 0; }

    double getScalar(const std::string& k, double d) const
    {
        return found(k) ? std::stod(entries.at(k)) : d;
    }

    int getLabel(const std::string& k, int d) const
    {
        return found(k) ? std::stoi(entries.at(k)) : d;
    }

    bool getBool(const std::string& k, bool d) const
    {
        return found(k) ? entries.at(k) == "true" : d;
    }

    std::string getWord(const std::string& k, const std::string& d) const
    {
        return found(k) ? entries.at(k) : d;
    }
};


//- A method as a user library would add one: rbf with its displacements
//  scaled by a keyword of its own, testGain (> 0), read in its constructor
class ScaledRbfMethod
:
    public rbfq::RbfMethod
{
public:

    double gain;

    static void readKeywords(const rbfq::KeywordSource& k, rbfq::MotionSettings&)
    {
        if (!(k.getScalar("testGain", 1) > 0))
        {
            throw rbfq::InputError("testGain", "testGain must be > 0");
        }
    }

    static rbfq::MethodKeywords keywords()
    {
        rbfq::MethodKeywords k;
        k.names = {"testGain"};
        k.read = &ScaledRbfMethod::readKeywords;
        return k;
    }

    explicit ScaledRbfMethod(const rbfq::MethodContext& c)
    :
        rbfq::RbfMethod(c),
        gain(c.keywords ? c.keywords->getScalar("testGain", 1) : 1)
    {}

    std::string type() const { return "scaledRbfTest"; }

    void solve
    (
        const rbfq::PointArray& d,
        const std::vector<rbfq::RigidMotion>& m,
        rbfq::PointArray& out,
        rbfq::MotionTimings& t
    )
    {
        rbfq::RbfMethod::solve(d, m, out, t);
        out *= gain;
    }
};

} // End anonymous namespace

RBFQ_ADD_METHOD(ScaledRbfMethod, "scaledRbfTest")


TEST(MethodKeywords, EachMethodDeclaresItsOwn)
{
    const std::vector<std::string> all = rbfq::MotionMethod::allKeywordNames();
    for (const char* k : {"weight", "weightShapeParameter", "hybridBlend", "rotationTaper", "testGain"})
    {
        EXPECT_TRUE(std::count(all.begin(), all.end(), k)) << k;
    }
    EXPECT_TRUE(std::is_sorted(all.begin(), all.end()));
    EXPECT_TRUE(rbfq::MotionMethod::keywordsOf("rbf").names.empty());
    EXPECT_TRUE(rbfq::MotionMethod::keywordsOf("hybrid").names.size() == 4);
    EXPECT_TRUE(rbfq::MotionMethod::keywordsOf("rigidMotionRbf").polynomialByDefault);
    EXPECT_FALSE(rbfq::MotionMethod::keywordsOf("hybrid").polynomialByDefault);
    EXPECT_TRUE(rbfq::MotionMethod::keywordsOf("noSuchMethod").names.empty());
}


TEST(MethodKeywords, HybridReadsAndChecksItsKeywords)
{
    MapKeywords k;
    rbfq::MotionSettings s;
    s.method = "hybrid";
    rbfq::MotionMethod::readKeywords(k, s);
    EXPECT_EQ(s.weight, "Gaussian");
    EXPECT_EQ(s.hybridBlend, "gapAware");
    EXPECT_EQ(s.weightParameters.shapeParameter, -1);  // set from the geometry
    k.entries["weightShapeParameter"] = "0.5";
    rbfq::MotionMethod::readKeywords(k, s);
    EXPECT_EQ(s.weightParameters.shapeParameter, 0.5);
    k.entries["weightShapeParameter"] = "-1";
    EXPECT_THROW(rbfq::MotionMethod::readKeywords(k, s), rbfq::InputError);
    k.entries.erase("weightShapeParameter");

    k.entries["weight"] = "WendlandC0";
    k.entries["hybridBlend"] = "thesis";
    rbfq::MotionMethod::readKeywords(k, s);
    EXPECT_EQ(s.weight, "WendlandC0");
    EXPECT_EQ(s.hybridBlend, "thesis");

    k.entries["hybridBlend"] = "gapaware";
    try
    {
        rbfq::MotionMethod::readKeywords(k, s);
        FAIL() << "no error for an unknown hybridBlend";
    }
    catch (const rbfq::InputError& e)
    {
        EXPECT_EQ(e.keyword(), "hybridBlend");
        EXPECT_EQ(e.choices(), rbfq::HybridMethod::blendNames());
    }

    k.entries["hybridBlend"] = "thesis";
    k.entries["weight"] = "gauss";
    EXPECT_THROW(rbfq::MotionMethod::readKeywords(k, s), rbfq::InputError);
    k.entries["weight"] = "Gaussian";

    // rotationReach: -1 when not given (set from the geometry), >= 0
    EXPECT_EQ(s.rotationReach, -1);
    k.entries["rotationReach"] = "0.25";
    rbfq::MotionMethod::readKeywords(k, s);
    EXPECT_EQ(s.rotationReach, 0.25);
    k.entries["rotationReach"] = "-0.25";
    try
    {
        rbfq::MotionMethod::readKeywords(k, s);
        FAIL() << "no error for a negative rotationReach";
    }
    catch (const rbfq::InputError& e)
    {
        EXPECT_EQ(e.keyword(), "rotationReach");
    }
}


TEST(MethodKeywords, RigidMotionRbfReadsTheTaper)
{
    MapKeywords k;
    rbfq::MotionSettings s;
    s.method = "rigidMotionRbf";
    rbfq::MotionMethod::readKeywords(k, s);
    EXPECT_EQ(s.rotationTaper, -1);     // the default: set from the geometry
    k.entries["rotationTaper"] = "0.5";
    rbfq::MotionMethod::readKeywords(k, s);
    EXPECT_EQ(s.rotationTaper, 0.5);
    k.entries["rotationTaper"] = "-0.1";
    EXPECT_THROW(rbfq::MotionMethod::readKeywords(k, s), rbfq::InputError);

    // rbf reads none: rotationTaper is not its keyword
    s.method = "rbf";
    s.rotationTaper = 0;
    rbfq::MotionMethod::readKeywords(k, s);
    EXPECT_EQ(s.rotationTaper, 0);
}


TEST(MethodKeywords, AUserMethodReadsKeywordsOfItsOwn)
{
    rbfq::PointArray centres(4, 3), points(2, 3);
    centres << 0, 0, 0,  1, 0, 0,  0, 1, 0,  0, 0, 1;
    points << 0.2, 0.2, 0.2,  0.4, 0.1, 0.3;
    rbfq::MotionSettings s;
    s.method = "scaledRbfTest";
    s.kernelParameters.supportRadius = 5;

    MapKeywords k;
    k.entries["testGain"] = "-2";
    EXPECT_THROW(rbfq::MotionMethod::readKeywords(k, s), rbfq::InputError);

    k.entries["testGain"] = "3";
    rbfq::MotionMethod::readKeywords(k, s);
    rbfq::MeshMotion plain(centres, points, s);
    rbfq::MeshMotion scaled(centres, points, s, std::vector<int>(), &k);

    rbfq::PointArray d(4, 3);
    d.setRandom();
    rbfq::PointArray a(2, 3), b(2, 3);
    rbfq::MotionTimings t;
    plain.solve(d, std::vector<rbfq::RigidMotion>(), a, t);
    scaled.solve(d, std::vector<rbfq::RigidMotion>(), b, t);
    EXPECT_LT((b - 3*a).norm(), 1e-12*(1 + a.norm()));
}
