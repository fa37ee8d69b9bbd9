// The whole live path for one avatar (Kinect v2 frames, or Azure Kinect frames read as Kinect v2): pick a body, undo the SDK's facing-away swap, filter, keep
// bone lengths steady, solve. Owns its working copy of the body; allocation-free per frame.
using System;

namespace KinectMocap
{
    public sealed class RetargetPipeline
    {
        private readonly Body _body = new Body();
        private readonly BodyFrame _mapped = new BodyFrame(JointSets.KinectV2);
        private readonly TurnAroundCorrector _turn = new TurnAroundCorrector();
        private readonly BodyFilter _filter;
        private readonly BoneLengthStabilizer _lengths;
        private long _lastTimestamp;
        private bool _hasTimestamp;
        private ulong _lastId;

        public RetargetPipeline(AvatarDefinition avatar, RetargetOptions? options = null, BodyFilterSettings? filter = null)
        {
            Solver = new RetargetSolver(avatar, options);
            Filter = filter ?? BodyFilterSettings.LivePreset(BodyFilterPreset.Default);
            _filter = new BodyFilter(JointSets.KinectV2, Filter);
            _lengths = new BoneLengthStabilizer(JointSets.KinectV2);
        }

        public RetargetSolver Solver { get; }

        public BodySelector Selector { get; } = new BodySelector();

        /// <summary>The filter settings in use; call <see cref="ApplyFilterSettings"/> after changing them.</summary>
        public BodyFilterSettings Filter { get; }

        /// <summary>Undo the left/right swap of a person facing away (on by default).</summary>
        public bool CorrectTurnAround { get; set; } = true;

        /// <summary>Hold each segment at its running median length (off by default: it changes limb
        /// directions slightly when the sensor's lengths are right).</summary>
        public bool StabilizeBoneLengths { get; set; }

        /// <summary>Optional smoothing of the solved rotations (null: off, the default).</summary>
        public PoseSmoother? RotationSmoothing { get; set; }

        /// <summary>Whether the followed person currently faces away from the sensor.</summary>
        public bool FacingAway => _turn.FacingAway;

        public void ApplyFilterSettings() => _filter.Configure(Filter);

        public void Reset()
        {
            _hasTimestamp = false;
            _turn.Reset();
            _filter.Reset();
            _lengths.Reset();
            RotationSmoothing?.Reset();
            Selector.Reset();
            Solver.Reset();
        }

        /// <summary>An Azure Kinect frame read as Kinect v2 (the extras in slots 25..31), into a frame
        /// this pipeline owns; allocation-free once its bodies exist.</summary>
        private BodyFrame MapAzure(BodyFrame azure)
        {
            AzureKinectMapping.ToKinectV2(azure, _mapped);
            return _mapped;
        }

        /// <summary>Runs one Kinect v2 or Azure Kinect frame into <paramref name="pose"/>; false when no body was
        /// tracked (the pose then holds, then eases to rest).</summary>
        public bool Process(BodyFrame frame, HumanoidPose pose)
        {
            if (frame.JointSet == JointSets.AzureKinect)
                frame = MapAzure(frame);
            else if (frame.JointSet != JointSets.KinectV2)
                throw new ArgumentException($"the pipeline takes Kinect v2 or Azure Kinect frames; got {frame.JointSet.Name}");
            float dt = _hasTimestamp ? (float)((frame.Timestamp - _lastTimestamp) / (double)BodyFrame.TicksPerSecond) : 0f;
            _lastTimestamp = frame.Timestamp;
            _hasTimestamp = true;
            Solver.FloorPlane = frame.FloorPlane;

            var source = Selector.Select(frame);
            if (source == null)
            {
                _body.IsTracked = false;
                return Solver.Solve(_body, frame.Timestamp, pose);
            }
            _body.CopyFrom(source);
            // The solver works from positions only; filtering the SDK's joint orientations would
            // cost more than the rest of the filter for nothing.
            _body.HasOrientations = false;
            if (_body.TrackingId != _lastId)
            {
                _lastId = _body.TrackingId;
                _lengths.Reset();
            }
            if (CorrectTurnAround)
                _turn.Correct(_body);
            var chestBefore = _body.Positions[(int)KinectV2Joint.SpineShoulder];
            var headBefore = _body.Positions[(int)KinectV2Joint.Head];
            _filter.Step(_body, dt);
            if (StabilizeBoneLengths)
                _lengths.Step(_body);
            AzureKinectExtras.FollowAnchors(_body, chestBefore, headBefore);
            bool solved = Solver.Solve(_body, frame.Timestamp, pose);
            if (RotationSmoothing != null)
            {
                RotationSmoothing.Step(pose, dt);
                Solver.UpdateWorld(pose);
            }
            return solved;
        }
    }
}
