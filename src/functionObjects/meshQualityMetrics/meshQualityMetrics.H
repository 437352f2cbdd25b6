/*---------------------------------------------------------------------------*\
  rbfQuaternion: RBF/quaternion mesh motion for OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of rbfQuaternion, distributed under the GNU General
    Public License version 3 or later (the licence of OpenFOAM).

Class
    Foam::functionObjects::meshQualityMetrics

Group
    grpFieldFunctionObjects

Description
    Knupp's mesh quality metrics of every cell against the same cell in a
    reference mesh (doc/method.md): relative size f_size, shape
    f_shape and size-shape f_ss = f_size f_shape, all in [0, 1] and 0 for a
    degenerate or invalid cell, with their statistics per time step.  For
    moving meshes: any dynamic-mesh solver (moveDynamicMesh, pimpleFoam,
    ...), or afterwards with -postProcess / postProcess.

    A thin layer: the metrics are those of the plain C++ core
    (src/core/quality: rbfq::MeshQuality, whose header says which metric
    each kind of cell gets: Knupp's exact triangle and tetrahedron shapes,
    his corner-based quadrilateral and hexahedron shapes, the same for
    prisms and pyramids, a documented tetrahedral decomposition for other
    polyhedra).  This class converts OpenFOAM's mesh to the core's arrays,
    reduces the statistics across processors and writes them.

    One-cell-thick 2D meshes (mesh.nSolutionD() == 2) are measured through
    their in-plane faces: per cell, its largest face on an empty or wedge
    patch; f_size then compares in-plane areas.

    Validity is OpenFOAM's: a cell is invalid ("inverted" in the messages
    and in stopAtInverted) when checkMesh and polyMesh::checkMeshMotion
    count it as a failure: its volume (2D: signed in-plane area) is not
    positive, or one of its face pyramids (cell centre to face) is
    wrongly oriented, below OpenFOAM's minPyrVol -SMALL.  Volumes, face
    and cell centres are computed as OpenFOAM computes them
    (rbfq::MeshQuality), so that the counts are checkMesh's: "Zero or
    negative cell volume detected for N cells" and "Error in face
    pyramids: N faces are incorrectly oriented" (the latter counts wrong
    pyramids, a face twice when both of its pyramids are wrong, in serial
    and in parallel alike); tests/integration/qualityInverted.sh and
    qualityFacePyramids.sh check that.  On hexahedral and polyhedral
    meshes the face pyramids turn over long before the volumes do.  An
    invalid cell gets f_shape = f_ss = 0; a valid cell never gets f_shape
    = 0 (see rbfq::MeshQuality: a valid cell whose corner metric is 0 is
    measured through its tetrahedral decomposition).

    Every execution (executeControl) appends a row to
    postProcessing/\<name\>/\<startTime\>/meshQualityMetrics.dat:
        time, [angle,] cells, mean, standard deviation and minimum of f_ss,
        minimum of f_shape, inverted (cells of non-positive volume),
    then, with \c patches and \c distance, the same six for the cells whose
    centre is within \c distance of those patches (measured once, on the
    mesh at construction, with OpenFOAM's patchWave), then
        wrongPyramids (wrongly oriented face pyramids), wrongPyramidCells
        (cells with one), invalid (cells invalid for OpenFOAM: either),
    and, with \c patches, the same three near the patches.  (The validity
    counts come last so that readers of the earlier columns by position
    keep their columns.)  The header's comment lines say what each column
    is.  A row is also written for the start time when a run starts.  The
    standard deviation is the population one.

    At the times the solver writes (and at every time in -postProcess mode)
    the cell fields fSize, fShape and fSizeShape are written, for ParaView.

    The first time invalid cells appear, a message gives that time, the
    counts of both kinds and the last time without invalid cells, with
    their motion angles when \c angle or \c omega is given: the last of
    these is the critical angle (doc/method.md: the last angle before the
    first invalid mesh, so run the motion in small steps, e.g. one degree per
    time step).

    stopAtInverted: at the first execution with invalid cells (a non-
    positive volume or a wrong face pyramid) the run is ended there,
    cleanly (exit status 0): the end time is set to the current time, so
    the solver's loop stops at once.  Nothing is written for the invalid
    mesh by this function object or by the stop (no writeNow, no extra
    step, no fields): a time directory of the invalid mesh exists only if
    that time was one of the solver's regular write times, because solvers
    write before function objects execute (no function object can prevent
    that).  The last valid state is the last regular write before it.
    Ignored in -postProcess mode.

Usage
    In system/controlDict:
    \verbatim
    functions
    {
        quality
        {
            type            meshQualityMetrics;
            libs            ("librbfQuaternionFunctionObjects.so");

            // Optional
            executeControl  timeStep;   // when the table gets a row
            executeInterval 1;
            writeControl    timeStep;   // fields: only at the solver's
            writeInterval   1;          //   write times anyway
            reference       points0;    // or initial
            writeFields     true;
            patches         (leaf);     // near-wall statistics ...
            distance        0.05;       // ... within this distance
            stopAtInverted  true;
            angle           table ((0 0) (1 90));  // [deg] of time, or
            // omega        constant 1.5708;       // [rad/s], integrated
        }
    }
    \endverbatim

    \table
        Property       | Description                            | Type | Reqd | Deflt
        type           | meshQualityMetrics                     | word | yes  |
        libs           | (librbfQuaternionFunctionObjects.so)   | list | yes  |
        reference      | points0: the motion solver's reference points (the points0 file, else constant/polyMesh/points, as points0MotionSolver reads them); initial: the mesh when this object is built | word | no | points0
        writeFields    | write fSize, fShape, fSizeShape         | bool | no   | true
        patches        | patches for near-wall statistics       | wordRes | no |
        distance       | near-wall distance (with patches)      | scalar | with patches |
        stopAtInverted | end the run at the first invalid cell (non-positive volume or wrong face pyramid) | bool | no | false
        angle          | motion angle [deg], Function1 of time  | Function1 | no |
        omega          | angular velocity [rad/s], Function1 of time, integrated from 0 as solidBody rotatingMotion does | Function1 | no |
        writeToFile    | write the table                        | bool | no   | true
        log            | one line per execution to the log      | bool | no   | true
    \endtable

    Also usable as post-processing:
    \verbatim
    postProcess        # with the function in controlDict, or
    moveDynamicMesh -postProcess -latestTime
    \endverbatim
    With \c reference \c initial, post-processing measures against the
    first time processed: include the start time (or use points0).

SourceFiles
    meshQualityMetrics.C

See also
    rbfq::MeshQuality, rbfq::KnuppMetrics, rbfq::QualityStatistics

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_meshQualityMetrics_H
#define functionObjects_meshQualityMetrics_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "Enum.H"
#include "Function1.H"
#include "wordRes.H"
#include "pointField.H"

#include "MeshQuality.H"
#include "QualityStatistics.H"

#include <memory>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                     Class meshQualityMetrics Declaration
\*---------------------------------------------------------------------------*/

class meshQualityMetrics
:
    public fvMeshFunctionObject,
    public writeFile
{
public:

    //- Choice of reference mesh
    enum class referenceType
    {
        points0,    //!< the motion solver's reference points
        initial     //!< the mesh when the function object is built
    };

    //- Names of referenceType
    static const Enum<referenceType> referenceTypeNames;


private:

    // Private data

        //- Reference mesh choice
        referenceType reference_;

        //- Write the cell fields
        bool writeFields_;

        //- End the run at the first invalid cell
        bool stopAtInverted_;

        //- Patches for the near-wall statistics (empty: none)
        wordRes patches_;

        //- Near-wall distance
        scalar distance_;

        //- Motion angle [deg] of time, optional
        autoPtr<Function1<scalar>> angle_;

        //- Angular velocity [rad/s] of time, optional
        autoPtr<Function1<scalar>> omega_;

        //- The core's evaluator (connectivity and reference measures)
        std::unique_ptr<rbfq::MeshQuality> quality_;

        //- Per-cell values of the last evaluation
        rbfq::MeshQuality::Values values_;

        //- Near-wall cells (1) of this processor; empty without patches
        std::vector<char> nearWall_;

        //- Time index of the last evaluation (-1: none)
        label evaluatedIndex_;

        //- Whether a time without invalid cells was seen
        bool haveValid_;

        //- Last time without invalid cells
        scalar lastValidTime_;

        //- Whether invalid cells were reported already
        bool invertedReported_;


    // Private Member Functions

        //- Build the core from OpenFOAM's mesh and the reference points
        void build(const pointField& reference);

        //- The reference points chosen by reference_
        tmp<pointField> referencePoints() const;

        //- Set the near-wall cells
        void setNearWall();

        //- Evaluate the metrics for the current mesh, once per time index
        void evaluate();

        //- Statistics over all processors (of the masked cells if given)
        rbfq::QualityStatistics statistics
        (
            const std::vector<char>* mask
        ) const;

        //- Whether an angle is given
        bool hasAngle() const;

        //- Motion angle [deg] at time t
        scalar angle(const scalar t) const;

        //- Write the table's header
        void writeFileHeader(Ostream& os);

        //- Evaluate, append a table row, log, handle inversion
        void executeNow();

        //- Report and, if asked, stop at the first invalid cells
        void checkInverted(const rbfq::QualityStatistics& all);

        //- No copy construct
        meshQualityMetrics(const meshQualityMetrics&) = delete;

        //- No copy assignment
        void operator=(const meshQualityMetrics&) = delete;


public:

    //- Runtime type information
    TypeName("meshQualityMetrics");


    // Constructors

        //- Construct from name, Time and dictionary
        meshQualityMetrics
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~meshQualityMetrics() = default;


    // Member Functions

        //- Read the settings
        virtual bool read(const dictionary& dict);

        //- Evaluate and append a row to the table
        virtual bool execute();

        //- Write the cell fields at write times (always in -postProcess)
        virtual bool write();

        //- Topology change: the current mesh becomes the reference
        virtual void updateMesh(const mapPolyMesh& mpm);

        //- Points moved: nothing to do (evaluated from the points)
        virtual void movePoints(const polyMesh& mesh);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
