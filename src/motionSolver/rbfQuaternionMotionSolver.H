/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | rbfQuaternion: RBF/quaternion mesh motion
   \\    /   O peration     |
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of rbfQuaternion, an add-on library for OpenFOAM.

    rbfQuaternion is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version.  See <http://www.gnu.org/licenses/>.

Class
    Foam::rbfQuaternionMotionSolver

Group
    grpMeshMotionSolvers

Description
    Mesh motion by radial-basis-function (RBF) interpolation from the
    boundary, with three methods:
      - rbf: the RBF interpolation of the boundary displacement;
      - hybrid: the RBF blended with the rigid motion (quaternion and
        translation) of the closest boundary point, in which the quaternion
        motion rules near walls, so that boundary-layer cells keep their
        shape, and the RBF far from them; the blend falls to the RBF where
        the closest boundary point switches to another body (hybridBlend
        gapAware), or is the thesis's w(d) (hybridBlend thesis); on a body
        that bends it ends at rotationReach;
      - rigidMotionRbf: the boundary points' rigid motions themselves, as
        twists (rotation vector and moment), are interpolated and applied at
        every point: large rotations (past 180 degrees and full turns),
        several bodies moving differently, bodies beside fixed walls.  It
        keeps the branch of every boundary rotation from step to step and
        writes it with every time to <time>/uniform/rbfQuaternionState, read
        back when a run starts from that time (restart).  Within
        rotationTaper of another body that turns differently (a slat or a
        flap beside the main element, a body against a fixed wall), each
        boundary point hands the interpolation only a share of its
        rotation, with the translation that keeps its own motion exact,
        falling smoothly to a pure translation at the other body's wall:
        rotation data that jump across a narrow gap would make the RBF fit
        oscillate and, times the lever arm, throw cells far from the bodies
        (rotationTaper 0 turns this off).

    Every step:
      - the motion of each moving patch is taken from its solid-body motion
        function (given in this dictionary) or from its condition in
        0/pointDisplacement (fixedValue, uniformFixedValue,
        solidBodyMotionDisplacement, or one set by another library, e.g. a
        fluid-structure coupling; the file is optional when every motion
        is given here);
      - from the reference and deformed area-weighted point normals (and, in
        3D, the edges around each point), a quaternion and a translation are
        built at every moving boundary point; static patches do not move;
      - the RBF weights are fitted to the boundary displacements (one
        factorization, done at set-up, reused every step) and every other
        mesh point is moved by the RBF or the hybrid blend.

    The centres are all points of the moving and static patches (gathered
    over all processors, so that parallel runs give the serial result).
    One-cell-thick 2D meshes (empty front and back) are handled in the
    plane: the front and back points of a column get the same in-plane
    displacement, rotations are about the plane's normal.

    Constraint patches: the points of symmetryPlane and symmetry patches
    slide in their planes; with exactly one symmetryPlane patch the centres
    are mirrored across it, so a half-model moves as the whole model would.
    Static patches whose pointDisplacement condition is slip or
    fixedNormalSlip slide: their points are not centres, their
    interpolated displacement loses its normal component, a point of a
    curved patch is put back on the reference faces (rbfq::SlidingSurface),
    a point on two sliding patches slides along their intersection, and
    one also on a moving or static patch follows that patch.  The normal
    motion taken out is interpolated into the domain (past 10000 points
    with a dense system it is left out, with a warning).  Cyclic,
    cyclicAMI and other coupled patches are refused with an error naming
    the patch, its type and the alternatives.

    Axisymmetric (wedge) meshes (one pair of wedge patches) are moved in
    the meridional plane (rbfq::WedgeFrame): every point maps to the
    one-cell-thick slab (a, r, R phi), the 2D path moves the slab, and
    every point takes its new (a, r) at its own angle, so points of the
    wedge planes and of the axis stay on them to round-off.  A moving
    patch may translate along the axis, turn about it and deform in the
    meridional plane; a motion that moves the axis or leaves the wedge
    planes is a FatalIOError naming the patch, before anything is written.
    shapeRepair is not available on wedge meshes.

    Data reduction (thesis section 2.3, after Rendall and Allen): with many
    boundary points, the centres are a greedy selection where the
    interpolation errs most, continued when a step's error passes
    reselectTolerance; the error left at the other boundary points is
    carried into the domain by a local correction, so every wall point
    still gets exactly its motion.  The selection is written with the time,
    so a restart continues the same motion (doc/keywords.md, Data
    reduction).

    Shape repair (optional, shapeRepair sub-dictionary): the cells with a
    face pyramid (checkMesh's: OpenFOAM's face and cell centres) whose
    volume falls below minQuality of the reference's, with layers rings
    around them, get their points moved by an optimisation that raises the
    worst pyramid, untangling inverted ones (rbfq::ShapeOptimiser); a
    result not better in the worst pyramid is not applied.  Patch points
    keep their motion; the result does not depend on the decomposition
    (doc/keywords.md, shapeRepair; doc/design.md).

    Near-coincident boundary points are one centre, the moving patch's.

    Computed from the reference mesh (points0) and the current boundary
    motion: repeated steps never accumulate drift.

Usage
    In constant/dynamicMeshDict:
    \verbatim
    dynamicFvMesh       dynamicMotionSolverFvMesh;
    motionSolverLibs    ("librbfQuaternion.so");
    motionSolver        rbfQuaternion;

    rbfQuaternionCoeffs
    {
        movingPatches
        {
            leaf
            {
                solidBodyMotionFunction rotatingMotion;
                origin      (0 0 0);
                axis        (0 0 1);
                omega       0.0174532925199433;
            }
            flap    {}      // motion from 0/pointDisplacement
        }
        staticPatches       (outer);
        method              hybrid;     // or rbf, rigidMotionRbf
        kernel              WendlandC2;
        supportRadius       11;
        polynomial          false;
        weight              Gaussian;
        weightShapeParameter 1;
        hybridBlend         gapAware;
        shapeRepair         { minQuality 0.2; layers 3; }   // optional
    }
    \endverbatim

    Where:
    \table
        Property      | Description                         | Type | Reqd | Deflt
        movingPatches | dictionary patch -> motion, or list of patches (motion from pointDisplacement) | dict/wordRes | yes |
        staticPatches | patches that do not move (a slip or fixedNormalSlip one slides instead) | wordRes | no | all non-constraint patches not moving
        method        | rbf, hybrid or rigidMotionRbf       | word   | no  | hybrid
        kernel        | RBF kernel (see below)              | word   | no  | WendlandC2
        supportRadius | support radius of a compact kernel  | scalar | no  | the largest distance from a static boundary point to the moving patches (below)
        shapeParameter| shape parameter of a global kernel  | scalar | global kernels |
        polynomial    | add a linear polynomial to the RBF  | bool   | no  | false (true for multiquadric, thinPlateSpline, linearSpline, rigidMotionRbf)
        solver        | automatic, cholesky or indefinite   | word   | no  | automatic
        regularization| added to the RBF matrix's diagonal  | scalar | no  | 0
        maxConditionNumber | largest accepted condition estimate | scalar | no | 1e12
        evaluationCache | MiB per processor for the kernel values at the mesh points, stored once (0: never) | scalar | no | 512
        distanceScaling | factors of the distance's components (below) | vector | no | (1 1 1)
        weight        | hybrid weighting function           | word   | hybrid | Gaussian
        weightShapeParameter | shape parameter of the weight (1/length) | scalar | no | 2 over the moving patches' extent
        hybridBlend   | hybrid: gapAware (w falls to 0 where the closest body switches) or thesis | word | no | gapAware
        reduction     | data reduction: auto, on or off     | word   | no  | auto (on from 2000 boundary points unless the support is small)
        reductionTolerance | selection stops at this boundary error, relative to the largest boundary value | scalar | no | 1e-3
        reselectTolerance | selection goes on when a step's error exceeds this | scalar | no | 1e-2
        minCentres    | centres of the first selection     | label  | no  | 32
        maxCentres    | most centres the selection takes   | label  | no  | 4000
        correctionRadius | reach of the wall correction    | scalar | no  | a quarter of the moving patches' extent
        correctionNeighbours | boundary points per correction stencil | label | no | 8
        rotationTaper | rigidMotionRbf: reach of the rotations' taper near another body that turns differently (0: none) | scalar | no | a quarter of the moving patches' extent
        rotationReach | rigidMotionRbf: where bodies turn differently, beyond this distance from the moving patches the rotations fade (to 3 times it) into the rbf method's displacements; hybrid: where a body bends, its blend ends there (0: nowhere) | scalar | no | a twentieth of the moving patches' extent
        checkMotion   | a step that gives an invalid mesh: warn, stop (FatalError, mesh not moved) or none | word | no | warn
        shapeRepair   | repair the cells the interpolation left badly shaped (below) | dict | no | none
    \endtable

    shapeRepair's entries:
    \table
        Property      | Description                         | Type | Reqd | Deflt
        minQuality    | cells with a face pyramid below this fraction of its reference volume (0 to 1) are repaired | scalar | no | 0.2
        layers        | rings of cells around them repaired too | label | no | 3
        maxIterations | most optimiser iterations a step    | label  | no  | 200
        maxCells      | a larger region is not repaired (a warning) | label | no | 100000
    \endtable

    A dictionary with only movingPatches: the kernel is WendlandC2, its
    supportRadius the largest distance from a static boundary point to the
    moving patches, and the hybrid's weightShapeParameter 2 over the moving
    patches' extent; the log prints what was chosen, and an ill-conditioned
    system names the remedies (doc/keywords.md, The smallest dictionary;
    doc/defaults.md).

    distanceScaling (sx sy sz): the components of every distance are
    multiplied by these factors before the kernel sees them (on a wedge
    mesh: axial, radial, circumferential), so a factor below 1 spreads the
    motion further along that direction, as the directional diffusivity of
    displacementLaplacian does.  The boundary motion is still reproduced
    exactly; the default supportRadius is measured in the scaled
    distances.  Example: a body sliding along x in a channel, with
    distanceScaling (1 0.1 1), moves whole columns of cells with it.

    0/pointDisplacement is optional when every moving patch has its
    motion in movingPatches: without the file, the solver builds the field
    (fixedValue zero on every patch, the constraint type where the mesh
    has one: empty, wedge, symmetryPlane, symmetry, cyclic, processor) and
    writes it with every time; a restart reads it back.  A moving patch
    whose motion comes from pointDisplacement ({} or a list of names)
    without the file is a FatalIOError naming the patch and the file.

    Wedge meshes need nothing in the dictionary: the solver finds the
    wedge pair and its axis (logged: "axisymmetric (wedge) mesh: patches
    'back' and 'front', axis ... through ..."); give the moving patches
    motions along the axis (e.g. linearMotion with velocity along it) or
    meridional deformations (tutorials/axisymmetricCone).

    Patches: movingPatches (its keys or its list) and staticPatches take
    patch names, patch groups (e.g. wall) and quoted regular expressions
    ("flap.*"), as OpenFOAM's own patch lists do.  A group or a pattern
    leaves out processor and constraint patches; in staticPatches it also
    leaves out the moving patches (a moving patch named there is an
    error).  A selector that selects nothing, or a patch that two entries
    of the movingPatches dictionary select, is a FatalIOError.  The log
    lists the patches selected.

    checkMotion: every step, before the mesh moves, every cell and face of
    the moved mesh is checked with polyMesh::checkMeshMotion's criteria and
    arithmetic (rbfq::MeshValidity), in one pass and one reduction.  The
    warning or FatalError names the time, counts the invalid cells, wrong
    face pyramids, zero-area and over-90-degree faces, and locates the
    worst cell (doc/keywords.md, Motion check).

    Kernels: global (shapeParameter): Gaussian, multiquadric,
    inverseQuadratic, inverseMultiquadric, exponential; no parameter:
    thinPlateSpline, linearSpline (r: piecewise linear along a line, for
    large compressions);
    compact (supportRadius): WendlandC0, WendlandC2, WendlandC4, WendlandC6,
    CTPSC0, CTPSC1, CTPSC2a, CTPSC2b.  For the largest rotations with
    rigidMotionRbf, CTPSC0 ((1 - xi)^5, a cusp at the centres) with a wide
    support goes furthest of the kernels compared (with the polynomial);
    in narrow slots between bodies it stops where Wendland C0 stops.  The
    figures: doc/leafStudy.md, doc/fourElementAirfoilStudy.md,
    doc/aircraftStudy.md.

    Weights: Gaussian, exponential, WendlandC0, WendlandC2 (the Wendland
    weights scale with the largest wall distance of the mesh).  Unknown
    names, unknown keywords, unknown patches and non-positive parameters
    stop with a FatalIOError; a singular or ill-conditioned RBF system
    stops with the condition estimate and the remedies, before the mesh
    moves.

    Log: one line at set-up, one per step (time index, solve, evaluate,
    repair and check times, the largest boundary displacement); the shape
    repair logs a line where it acts (doc/keywords.md).

SourceFiles
    rbfQuaternionMotionSolver.C
    rbfQuaternionMotionSolverCheck.C
    rbfQuaternionMotionSolverRead.C
    rbfQuaternionMotionSolverRepair.C
    rbfQuaternionMotionSolverSetUp.C
    rbfQuaternionMotionSolverSettings.C
    rbfQuaternionMotionSolverState.C
    rbfQuaternionMotionSolverStep.C
    rbfQuaternionMotionSolverConstraints.C
    rbfQuaternionMotionSolverDefaults.C
    rbfQuaternionMotionSolverWedge.C
    rbfQuaternionMotionSolverSliding.C
    rbfQuaternionMotionSolverSlidingCorrection.C

\*---------------------------------------------------------------------------*/

#ifndef rbfQuaternionMotionSolver_H
#define rbfQuaternionMotionSolver_H

#include "displacementMotionSolver.H"
#include "solidBodyMotionFunction.H"
#include "PtrList.H"
#include "boolList.H"

#include "MeshMotion.H"
#include "BoundarySurface.H"
#include "BoundaryCentres.H"
#include "MirrorPlane.H"
#include "MotionPlane.H"
#include "WedgeFrame.H"
#include "SlidingSurface.H"
#include "RbfInterpolator.H"
#include "rbfqAsciiDictionary.H"
#include "ShapeOptimiser.H"

#include <memory>
#include <vector>
#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                  Class rbfQuaternionMotionSolver Declaration
\*---------------------------------------------------------------------------*/

class rbfQuaternionMotionSolver
:
    public displacementMotionSolver
{
    // Private Data

        //- Moving patch ids
        labelList movingPatchIDs_;

        //- Solid-body motion per moving patch (unset: from pointDisplacement)
        PtrList<solidBodyMotionFunction> patchMotions_;

        //- Static patch ids
        labelList staticPatchIDs_;

        //- The empty direction of a 2D case, -1 in 3D
        label emptyDir_ = -1;

        //- The plane of a 2D case (none in 3D)
        rbfq::MotionPlane plane_;

        //- The symmetry plane whose mirror images of the centres are
        //  centres too (the interpolated motion is then symmetric about
        //  it); inactive: none
        rbfq::MirrorPlane mirror_;

        //- Each moving patch gathered over all processors
        std::vector<rbfq::BoundarySurface> surfaces_;

        //- Per moving patch, per processor: local patch point -> merged point
        std::vector<std::vector<std::vector<int>>> pieceToMerged_;

        //- The centres and where each comes from
        std::unique_ptr<rbfq::BoundaryCentres> centres_;

        //- The points this processor moves (not on moving/static patches)
        labelList freePoints_;

        //- For each free point, its position among those evaluated (in 2D
        //  the front and back points of a column share one)
        labelList freeToUnique_;

        //- Free points on symmetryPlane and symmetry patches: they slide
        //  in their plane (their displacement is projected on it)
        labelList slidingPoints_;

        //- For each sliding point, the projection on the directions it may
        //  move in (I - n n for one plane, t t along the line where two
        //  meet, 0 where three meet)
        List<tensor> slidingProjections_;

        // Sliding patches (rbfQuaternionMotionSolverSliding.C)

            //- Static patches whose condition in pointDisplacement is slip
            //  or fixedNormalSlip: their points slide (not centres)
            labelList slipPatchIDs_;

            //- The reference surfaces of the curved sliding patches (slip,
            //  symmetry), each gathered over all processors
            std::vector<rbfq::SlidingSurface> slidingSurfaces_;

            //- For each sliding point, the curved surfaces it is put back
            //  on (indices into slidingSurfaces_; empty: planes only)
            List<labelList> slidingPointSurfaces_;

            //- The interpolation of the sliding points' corrections (their
            //  normal motion taken out) into the domain: centres the
            //  moving and static ones (value zero), then the sliding
            //  points of all processors, sorted; unset: no sliding points
            std::unique_ptr<rbfq::RbfInterpolator> slidingCorrection_;

            //- The number of moving and static centres in it
            label nSlidingCentres_ = 0;

            //- For each sliding point, its row among the sliding centres
            //  (-1: a symmetry patch's only, not corrected)
            labelList slidingRow_;

        //- The core's computation
        std::unique_ptr<rbfq::MeshMotion> motion_;

        //- What to do with a step that gives an invalid mesh: warn, stop
        //  or none
        word checkMotion_ = "warn";

        //- The motion check's geometry of the moved mesh (face centres and
        //  areas, cell centres and volumes), kept from step to step: fresh
        //  memory every step costs much of the check (page faults)
        vectorField checkFaceCentres_;
        vectorField checkFaceAreas_;
        vectorField checkCellCentres_;
        scalarField checkCellVolumes_;

        //- The shape repair's settings (shapeRepair sub-dictionary)
        struct ShapeRepairSettings
        {
            //- Given (the sub-dictionary is there)?
            bool active = false;

            //- Cells with a face pyramid below this fraction of its
            //  reference volume are repaired
            scalar minQuality = 0.2;

            //- Rings of cells around them repaired too
            label layers = 3;

            //- Most optimiser iterations a step
            label maxIterations = 200;

            //- Larger regions are not repaired (a warning)
            label maxCells = 100000;
        };

        ShapeRepairSettings shapeRepair_;

        //- The reference's face pyramid volumes, owner and neighbour side
        //  (computed when the repair first needs them; 0: left out)
        scalarField repairPyramids0Own_;
        scalarField repairPyramids0Nei_;

        //- The method's state (rigidMotionRbf: the branch of every
        //  centre's rotation), written with every time to
        //  <time>/uniform/rbfQuaternionState and read back on a restart;
        //  unset for methods without a state
        autoPtr<rbfqAsciiDictionary> state_;

        // A dictionary with only movingPatches (issue 19):
        // rbfQuaternionMotionSolverDefaults.C

            //- Was pointDisplacement built (no file at the start time)?
            bool displacementBuilt_ = false;

        // Axisymmetric (wedge) meshes (rbfQuaternionMotionSolverWedge.C)

            //- The wedge's meridional frame (inactive: no wedge)
            rbfq::WedgeFrame wedge_;

            //- The reference points in the slab (a, r, R phi) of a wedge
            //  mesh (empty otherwise): what the core sees
            pointField slabPoints0_;

            //- A wedge mesh's extent (the scale of its tolerances)
            scalar wedgeScale_ = 0;

        //- One step's motion of the moving patches
        struct BoundaryMotion
        {
            //- Per moving patch: the displacement of its gathered points
            std::vector<rbfq::PointArray> surfaceDisp;

            //- Per moving patch: the rigid motion of its gathered points
            std::vector<std::vector<rbfq::RigidMotion>> surfaceMotions;

            //- Per moving patch: the displacement of its local points
            List<vectorField> localDisp;

            //- The largest displacement of a moving patch point
            scalar maxDisp = 0;
        };

        //- One step's shape repair and motion check times (-1: not run)
        struct StepTimes
        {
            scalar repair = -1;
            scalar check = -1;
        };


    // Private Member Functions

        // Reading (rbfQuaternionMotionSolverRead.C)

            //- Reject keywords this solver does not know (misspellings)
            void checkKeywords() const;

            //- Read checkMotion
            void readCheckMotion();

            //- Read the shapeRepair sub-dictionary
            void readShapeRepair();

            //- The patches a selector of keyword names: a patch of that
            //  name, the patches of a group of that name, or those whose
            //  name or a group matches a pattern (FatalIOError if none)
            labelList selectPatches
            (
                const wordRe& selector,
                const char* keyword
            ) const;

            //- Read movingPatches: the patches and their motions
            void readMovingPatches();

            //- Read the motion of moving patch m from its dictionary (an
            //  empty one: from pointDisplacement)
            void readPatchMotion(const label m, const dictionary& pd);

            //- Check that the moving patches without a motion here have
            //  a condition in pointDisplacement that sets values
            void checkMovingConditions() const;

            //- Read staticPatches (default: every other non-constraint
            //  patch)
            void readStaticPatches();

            //- Read the patch selections and motions
            void readPatches();

        // Settings (rbfQuaternionMotionSolverSettings.C)

            //- Core settings from the dictionary (FatalIOError on bad
            //  values)
            rbfq::MeshMotion::Settings readSettings() const;

            //- Read the kernel and the parameter it takes into s
            void readKernel(rbfq::MeshMotion::Settings& s) const;

            //- Read the polynomial, solver and conditioning into s
            void readRbfOptions(rbfq::MeshMotion::Settings& s) const;

            //- Read the data reduction's keywords into s
            void readReduction(rbfq::MeshMotion::Settings& s) const;

        // Set-up (rbfQuaternionMotionSolverSetUp.C)

            //- Gather the patches, build centres and the core's set-up
            void setUp();

            //- The empty direction of a 2D case (FatalError for 1D)
            void findPlane();

            //- Gather every moving patch over the processors (surfaces_,
            //  pieceToMerged_)
            void gatherMovingPatches(const scalar mergeTol);

            //- The default lengths (a quarter of the moving patches'
            //  extent) of the settings that have none
            void defaultLengths
            (
                rbfq::MeshMotion::Settings& settings,
                const scalar mergeTol
            ) const;

            //- Collect the centres (centres_) from the moving and static
            //  patches of every processor
            void collectCentres(const scalar mergeTol);

            //- Find the points this processor moves (freePoints_) and
            //  return the positions to evaluate (2D: one per column)
            rbfq::PointArray findFreePoints();

            //- In parallel, share the reduction's error measurement over
            //  the processors
            void shareReduction(rbfq::MeshMotion::Settings& settings) const;

            //- Construct the core's motion (FatalError if it fails)
            void constructMotion
            (
                const rbfq::MeshMotion::Settings& settings,
                const rbfq::PointArray& freePositions
            );

            //- The set-up's log line
            void logSetUp(const scalar setUpTime) const;

        // Boundary constraints (rbfQuaternionMotionSolverConstraints.C)

            //- Reject the patches this solver cannot follow (wedge,
            //  cyclic)
            void checkConstraintPatches() const;

            //- Find the sliding points of symmetry patches (not on
            //  moving or static patches) and their projections
            void findSlidingPoints(const boolList& onBoundary);

            //- The symmetry plane to mirror the centres across, if there
            //  is exactly one symmetryPlane patch
            void findMirrorPlane();

        // Defaults of a minimal dictionary
        // (rbfQuaternionMotionSolverDefaults.C)

            //- The start time's pointDisplacement, unregistered, with the
            //  read option r
            static IOobject displacementIO
            (
                const polyMesh& mesh,
                const IOobject::readOption r = IOobject::NO_READ
            );

            //- Has the start time a pointDisplacement file (collective;
            //  FatalError if only some processors have one)?
            static bool displacementFileFound(const polyMesh& mesh);

            //- The start time's pointDisplacement: read if there is a
            //  file, else fixedValue zero on every patch (constraint
            //  patches: their constraint type); unregistered, with
            //  NO_READ (the copy the base class makes must not read again)
            static tmp<pointVectorField> readOrBuildDisplacement
            (
                const polyMesh& mesh
            );

            //- Without a pointDisplacement file, a moving patch whose
            //  motion comes from it is a FatalIOError naming the patch
            //  and the file
            void checkDisplacementFile() const;

            //- A compact kernel without a supportRadius in the dictionary?
            bool supportRadiusDefaulted
            (
                const rbfq::MeshMotion::Settings& s
            ) const;

            //- The default support radius (the largest distance from a
            //  static centre to the closest moving one; none static: from
            //  a free point, over the processors) into settings, and the
            //  log line of the defaults chosen (collective)
            void defaultSupportRadius
            (
                rbfq::MeshMotion::Settings& settings,
                const rbfq::PointArray& freePositions,
                const scalar mergeTol
            ) const;

            //- For the ill-conditioned system's error: that the radius
            //  was the default, and the remedies ("" if it was given)
            std::string defaultRadiusRemedies
            (
                const rbfq::MeshMotion::Settings& settings
            ) const;

        // Sliding patches (rbfQuaternionMotionSolverSliding.C)

            //- Move the static patches with a slip or fixedNormalSlip
            //  condition to slipPatchIDs_
            void readSlipPatches();

            //- A fixedNormalSlip condition's unit n (FatalIOError if zero,
            //  or if its fixedValue has a normal component)
            vector fixedNormalSlipNormal(const label patchi) const;

            //- A patch's reference surface gathered over all processors
            //  and merged (map: per processor, local point -> merged)
            rbfq::BoundarySurface gatheredPatch
            (
                const polyPatch& pp,
                const scalar mergeTol,
                std::vector<std::vector<int>>& map
            ) const;

            //- The tolerance of merging near-coincident points: 1e-9 of
            //  the mesh's extent (the set-up's and the sliding patches')
            scalar mergeTolerance() const;

            //- The reference unit normals of a sliding patch at every mesh
            //  point (zero off the patch, parallel-consistent); surfacei:
            //  its entry of slidingSurfaces_ if curved, else -1
            tmp<vectorField> slidingNormals(const label patchi, label& surfacei);

            //- Put the sliding points of curved patches back on their
            //  reference surfaces
            void slideOnSurfaces(vectorField& disp) const;

            //- Set up the correction of the sliding points' normal motion
            //  (slidingCorrection_), after the motion's set-up
            //  (rbfQuaternionMotionSolverSlidingCorrection.C)
            void setUpSlidingCorrection();

            //- Slide the sliding points (their normal motion out, back on
            //  curved surfaces) and carry the change into the domain
            //  (rbfQuaternionMotionSolverSlidingCorrection.C)
            void slidePoints(vectorField& disp);

            //- The set-up's line on the sliding points, per patch
            void logSliding
            (
                const labelList& patchCounts,
                const labelList& patchSurface,
                const label nMultiple
            ) const;

        // State (rbfQuaternionMotionSolverState.C)

            //- Read the method's state of the start time, if there is one
            void readState();

            //- Copy the method's state into state_ (written with the time)
            void storeState();

        // Axisymmetric (wedge) meshes (rbfQuaternionMotionSolverWedge.C)

            //- Find the wedge pair and its axis: false without wedge
            //  patches; FatalError for other than one pair, inconsistent
            //  axes, or shapeRepair
            bool findWedge();

            //- The reference points as the core sees them: points0(), or a
            //  wedge mesh's slab points
            const pointField& refPoints0() const;

            //- FatalIOError (naming the patch) if moving patch m's
            //  solid-body motion now moves the wedge's axis
            void checkWedgeMotion(const label m) const;

            //- Moving patch m's local displacements as slab displacements
            //  (da, dr, 0), after checking they keep the wedge planes and
            //  the axis (FatalIOError naming the patch)
            vectorField wedgeSlabDisplacement
            (
                const label m,
                const vectorField& localDisp
            ) const;

            //- The slab displacements of the given points in disp put back
            //  at each point's own angle
            void wedgeToPhysical
            (
                const labelUList& pointIDs,
                vectorField& disp
            ) const;

            //- Moving patch m's local displacements reduced to their
            //  meridional parts (da, dr) at each point's own angle
            void wedgeBoundaryDisplacement
            (
                const label m,
                vectorField& localDisp
            ) const;

        // Per step (rbfQuaternionMotionSolverStep.C)

            //- A point in the plane of a 2D case (the position itself in
            //  3D)
            point project(const point& p) const;

            //- Displacement of the points of moving patch m (local patch
            //  points): its solid-body motion, or its condition's values
            //  in pointDisplacement (evaluated by solve)
            tmp<vectorField> patchDisplacement(const label m) const;

            //- The displacement of moving patch m's gathered points
            //  (FatalError if not finite)
            rbfq::PointArray surfaceDisplacement
            (
                const label m,
                const vectorField& localDisp
            ) const;

            //- The boundary's motion this step
            BoundaryMotion gatherBoundaryMotion() const;

            //- Move the free points by the core's motion for the centres'
            //  displacements and rigid motions
            void moveFreePoints
            (
                const BoundaryMotion& boundary,
                rbfq::MeshMotion::Timings& timings
            );

            //- Set the points of the moving and static patches to exactly
            //  their motion, and their conditions' values
            void setBoundaryValues(List<vectorField>& localDisp);

            //- The shape repair and the motion check, if on
            StepTimes repairAndCheck();

            //- The step's log lines
            void logStep
            (
                const scalar totalTime,
                const rbfq::MeshMotion::Timings& timings,
                const StepTimes& times,
                const scalar maxBoundaryDisp
            ) const;

        // Motion check (rbfQuaternionMotionSolverCheck.C)

            //- Check the mesh of the moved points (checkMotion warn or
            //  stop: a warning or a FatalError with the failures' counts)
            void checkMovedMesh(const pointField& newPoints);

            //- For the check's message: where the worst invalid cell
            //  (flagged in badCell) is, and how far from the two closest
            //  moving or static patches (collective)
            std::string worstCellText
            (
                const pointField& newPoints,
                const vectorField& cellCtrs,
                const scalarField& cellVols,
                const std::vector<unsigned char>& badCell
            ) const;

        // Shape repair (rbfQuaternionMotionSolverRepair.C)

            //- Per cell, the smallest ratio of a face pyramid's volume (as
            //  checkMesh computes it: OpenFOAM's face and cell centres) to
            //  the reference's; GREAT for a cell without a reference
            //  pyramid.  The moved geometry goes into the check's fields
            //  (the check computes them again after the repair).
            scalarField cellPyramidQualities(const pointField& newPoints);

            //- The cells to repair (those below minQuality and layers rings
            //  around them): false if none, or too many (a warning)
            bool markRepairRegion
            (
                const scalarField& q,
                boolList& regionCell,
                label& nBad,
                label& nRegion
            ) const;

            //- The points the repair must not move: not free, or with a
            //  cell outside the region (on any processor)
            boolList repairBlockedPoints(const boolList& regionCell) const;

            //- This processor's part of the region as rbfq::RepairProblem
            //  takes it: its points, their node data, the cell codes
            void packRepairRegion
            (
                const boolList& regionCell,
                const boolList& blocked,
                const pointField& newPoints,
                DynamicList<label>& nodePoints,
                scalarField& nodeData,
                labelList& cellCodes
            ) const;

            //- Gather the region on the master, optimise there, return
            //  this processor's points of it (collective)
            pointField solveRepair
            (
                scalarField& nodeData,
                labelList& cellCodes,
                rbfq::ShapeOptimiser::Result& outcome,
                label& nMoving
            ) const;

            //- Repair the cells below shapeRepair's minQuality: move the
            //  free points of their region in disp (collective)
            void repairShapes(vectorField& disp);

        //- No copy construct
        rbfQuaternionMotionSolver(const rbfQuaternionMotionSolver&) = delete;

        //- No copy assignment
        void operator=(const rbfQuaternionMotionSolver&) = delete;

public:

    //- Runtime type information
    TypeName("rbfQuaternion");


    // Constructors

        //- Construct from polyMesh and IOdictionary
        rbfQuaternionMotionSolver
        (
            const polyMesh& mesh,
            const IOdictionary& dict
        );

        //- Construct from components
        rbfQuaternionMotionSolver
        (
            const polyMesh& mesh,
            const IOdictionary& dict,
            const pointVectorField& pointDisplacement,
            const pointIOField& points0
        );


    //- Destructor
    virtual ~rbfQuaternionMotionSolver();


    // Member Functions

        //- The current points: reference points plus displacement
        virtual tmp<pointField> curPoints() const;

        //- Compute the displacement of every point for the current time
        virtual void solve();

        //- Update after a topology change: redo the set-up
        virtual void updateMesh(const mapPolyMesh&);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
