// The weighted policy: every sensor's bodies in the reference space, matched into people, back views'
// label swap undone from the person's facing, and each joint a weighted, outlier-gated mean.
using System;
using System.Collections.Generic;
using System.Numerics;

namespace KinectMocap
{
    /// <summary>Kinect v2 joint set only (the label swap is its left/right table). Allocation-free after
    /// construction (the output frame grows to six bodies once); not thread-safe.</summary>
    internal sealed class WeightedFusion
    {
        private const int Joints = 25;
        // With measured noise, the agreement scale² is at least this times the squared distance two candidates are
        // expected to lie apart by their noise alone, so agreement only discounts what noise does not explain.
        private const float MeasuredAgreement = 4f;
        private const int MaxPerSensor = BodyFrame.MaxBodies;
        private const int NoView = -1;

        private readonly FusionSettings _s;
        private readonly RigidPose[] _poses;
        private readonly bool[] _poseIsIdentity;
        // Each pose as a matrix, built once: a matrix moves a point in 9 multiplies, a quaternion in about 30.
        private readonly Matrix4x4[] _poseMatrix;
        private readonly int _sensors;
        private readonly float _outlierGate2;
        private readonly float _agreementScale2;

        // Views: sensor k's body b, at slot k * 6 + b, read where it lies (never copied or changed): its positions
        // in the reference space (the body's own for an identity pose, else moved into _viewMoved[slot]), and
        // whether its left/right labels are read swapped (joint j's data at Opposite(j)).
        private readonly Body?[] _viewBody;
        private readonly Vector3[][] _viewPositions;
        private readonly Vector3[][] _viewMoved;
        private readonly bool[] _viewSwapped;
        private readonly Vector3[] _viewHips;
        private readonly bool[] _viewValid;
        private readonly float[] _viewWeight;
        private readonly float[] _viewDistance;
        // Each view's cosine between the person's facing and the direction to its sensor (1: seen from the front).
        private readonly float[] _viewFacing;
        // Each view's forward as labelled (before any swap), taken once per frame in Orient.
        private readonly Vector3[] _viewForward;
        private readonly bool[] _viewHasForward;

        // Clusters: one person as seen by several sensors; member of sensor k at [c * sensors + k].
        private readonly int[] _members;
        private readonly Vector3[] _centre;
        private readonly int[] _memberCount;
        private readonly int[] _clusterTrack;
        private int _clusters;

        // Matching scratch: squared hip distances of one sensor's views to the clusters before it, [b * clusters + c];
        // which of that sensor's views joined one; track-to-cluster costs, [t * clusters + c]; each track's cluster.
        private readonly float[] _viewToCluster;
        private readonly bool[] _joined = new bool[MaxPerSensor];
        // Each of that sensor's views' nearest free cluster within the gate (-1: none, or joined) and its squared distance.
        private readonly int[] _rowCluster = new int[MaxPerSensor];
        private readonly float[] _rowBest = new float[MaxPerSensor];
        private readonly float[] _trackCost;
        private readonly int[] _trackCluster = new int[BodyFrame.MaxBodies];

        private readonly FusedTrack[] _tracks = new FusedTrack[BodyFrame.MaxBodies];
        private readonly bool[] _trackTaken = new bool[BodyFrame.MaxBodies];
        private ulong _nextId = 1;

        // Per-joint candidates.
        private readonly Vector3[] _x;
        private readonly float[] _w;
        private readonly float[] _c;
        private readonly int[] _k;
        private readonly bool[] _tracked;
        private readonly float[] _sortValue;
        private readonly float[] _sortWeight;
        private readonly float[] _r2;
        // Each candidate's member precision before its state weight (measured weights: 1 / its sample's noise).
        private readonly float[] _p;
        private readonly float[] _scale2;
        // Whether this person's weights are measured precisions this frame (else the view rule's).
        private bool _measuredWeights;

        // The members of the cluster being fused, in sensor order: their joints and weights, read per joint.
        private int _memberViews;
        private readonly Vector3[][] _memberPositions;
        private readonly JointTrackingState[][] _memberStates;
        private readonly float[][] _memberConfidences;
        private readonly float[] _memberWeight;
        private readonly float[] _memberDistance;
        // Measured weights: each member's distance weight per joint, at the joint's own distance from the sensor
        // (indexed as the view's positions): a body spans a metre in depth, over which σ² grows about 4x at 2.5 m.
        private readonly float[][] _memberJointDistance;
        // The same by the distance rule alone, before the measured distance share (MeasuredNoise.DistanceShare).
        private readonly float[][] _memberJointRule;
        // Each member's position weight: measured inverse variance, or view × distance until measured.
        private readonly float[] _memberPrecision;
        private readonly float[] _memberFacing;
        // Each member's sample's share of a recorded frame's noise variance (AlignedStream.BlendVariance).
        private readonly float[] _memberBlend;
        private readonly int[] _memberSensor;
        // Each member's label map: joint j is read at _memberMap[m][j] (s_same, or s_opposite for a swapped view).
        private readonly int[][] _memberMap;
        private static readonly int[] s_same = SideMap(false);
        private static readonly int[] s_opposite = SideMap(true);

        // This instant's frames and each sensor's recorded frame nearest it (null: measure on the frames),
        // held for the call only; recorded joints moved into the reference space for the noise estimate.
        private IReadOnlyList<BodyFrame?>? _frames;
        private IReadOnlyList<BodyFrame?>? _recorded;
        private IReadOnlyList<float>? _blends;
        private readonly Vector3[][] _recordedMoved;

        public WeightedFusion(RigidPose[] poses, FusionSettings settings)
        {
            _poses = poses;
            _s = settings;
            _sensors = poses.Length;
            _outlierGate2 = settings.OutlierGate * settings.OutlierGate;
            _agreementScale2 = settings.AgreementScale * settings.AgreementScale;
            _poseIsIdentity = new bool[_sensors];
            _poseMatrix = new Matrix4x4[_sensors];
            for (int k = 0; k < _sensors; k++)
            {
                _poseIsIdentity[k] = poses[k].Position == Vector3.Zero && poses[k].Rotation == Quaternion.Identity;
                _poseMatrix[k] = Matrix4x4.CreateFromQuaternion(poses[k].Rotation);
                _poseMatrix[k].Translation = poses[k].Position;
            }
            int views = _sensors * MaxPerSensor;
            _viewBody = new Body?[views];
            _viewPositions = new Vector3[views][];
            _viewMoved = new Vector3[views][];
            for (int i = 0; i < views; i++)
            {
                _viewMoved[i] = new Vector3[Body.MaxJoints];
                _viewPositions[i] = _viewMoved[i];
            }
            _viewSwapped = new bool[views];
            _viewHips = new Vector3[views];
            _viewValid = new bool[views];
            _viewWeight = new float[views];
            _viewDistance = new float[views];
            _viewFacing = new float[views];
            _viewForward = new Vector3[views];
            _viewHasForward = new bool[views];
            int maxClusters = _sensors * MaxPerSensor;
            _members = new int[maxClusters * _sensors];
            _centre = new Vector3[maxClusters];
            _memberCount = new int[maxClusters];
            _clusterTrack = new int[maxClusters];
            _viewToCluster = new float[MaxPerSensor * maxClusters];
            _trackCost = new float[BodyFrame.MaxBodies * maxClusters];
            for (int t = 0; t < _tracks.Length; t++)
                _tracks[t] = new FusedTrack(_sensors);
            _x = new Vector3[_sensors];
            _w = new float[_sensors];
            _c = new float[_sensors];
            _k = new int[_sensors];
            _tracked = new bool[_sensors];
            _sortValue = new float[_sensors];
            _sortWeight = new float[_sensors];
            _r2 = new float[_sensors];
            _p = new float[_sensors];
            _scale2 = new float[_sensors];
            _memberPositions = new Vector3[_sensors][];
            _memberStates = new JointTrackingState[_sensors][];
            _memberConfidences = new float[_sensors][];
            _memberWeight = new float[_sensors];
            _memberDistance = new float[_sensors];
            _memberJointDistance = new float[_sensors][];
            _memberJointRule = new float[_sensors][];
            for (int k = 0; k < _sensors; k++)
            {
                _memberJointDistance[k] = new float[Body.MaxJoints];
                _memberJointRule[k] = new float[Body.MaxJoints];
            }
            _memberPrecision = new float[_sensors];
            _memberFacing = new float[_sensors];
            _memberBlend = new float[_sensors];
            _memberSensor = new int[_sensors];
            _memberMap = new int[_sensors][];
            _recordedMoved = new Vector3[_sensors][];
            for (int k = 0; k < _sensors; k++)
                _recordedMoved[k] = new Vector3[Body.MaxJoints];
        }

        public void Reset()
        {
            foreach (var t in _tracks)
                t.Active = false;
        }

        /// <summary><paramref name="recorded"/>: per sensor, the recorded frame nearest this instant
        /// (<see cref="AlignedStream.Recorded"/>), on which the noise is measured; null: measure on
        /// <paramref name="frames"/>. <paramref name="blends"/>: per sensor, its frame's <see cref="AlignedStream.BlendVariance"/>
        /// (null: all 1).</summary>
        public void Fuse(IReadOnlyList<BodyFrame?> frames, IReadOnlyList<BodyFrame?>? recorded, IReadOnlyList<float>? blends, FusedFrame output)
        {
            _frames = frames;
            _recorded = recorded;
            _blends = blends;
            LoadViews(frames);
            Cluster();
            AssignTracks();
            var frame = output.Frame;
            for (int t = 0; t < _tracks.Length; t++)
            {
                var track = _tracks[t];
                if (!track.Active)
                    continue;
                int c = _trackCluster[t];
                if (c < 0)
                {
                    if (++track.Missed > _s.TrackMemoryFrames)
                        track.Active = false;
                    continue;
                }
                track.Missed = 0;
                int index = frame.BodyCount;
                // FuseTwo and FuseJoint write every joint's position, state and confidence.
                FuseBody(c, track, frame.AddBody(Joints), index, output);
            }
            _frames = null;
            _recorded = null;
            _blends = null;
        }

        private void LoadViews(IReadOnlyList<BodyFrame?> frames)
        {
            for (int k = 0; k < _sensors; k++)
            {
                var frame = frames[k];
                int count = frame == null ? 0 : frame.BodyCount;
                for (int b = 0; b < MaxPerSensor; b++)
                {
                    int slot = k * MaxPerSensor + b;
                    _viewValid[slot] = false;
                    if (b >= count || !frame!.Bodies[b].IsTracked)
                        continue;
                    var body = frame.Bodies[b];
                    _viewBody[slot] = body;
                    _viewSwapped[slot] = false;
                    var positions = body.Positions;
                    if (!_poseIsIdentity[k])
                    {
                        var pose = _poseMatrix[k];
                        var moved = _viewMoved[slot];
                        for (int j = 0; j < Joints; j++)
                            moved[j] = Vector3.Transform(positions[j], pose);
                        positions = moved;
                    }
                    _viewPositions[slot] = positions;
                    if (TryHips(positions, body.States, out _viewHips[slot]))
                        _viewValid[slot] = true;
                }
            }
        }

        /// <summary>Vector3.DistanceSquared's (x² + y²) + z², the same bits, by multiply and adds: its dot-product
        /// instruction is slow on the Zen cores this is measured on.</summary>
        private static float Distance2(Vector3 a, Vector3 b)
        {
            var delta = a - b;
            var square = delta * delta;
            return square.X + square.Y + square.Z;
        }

        /// <summary>SpineBase when seen, else the mean of the joints that are.</summary>
        private static bool TryHips(Vector3[] positions, JointTrackingState[] states, out Vector3 hips)
        {
            if (states[(int)KinectV2Joint.SpineBase] != JointTrackingState.NotTracked)
            {
                hips = positions[(int)KinectV2Joint.SpineBase];
                return Rotations.IsFinite(hips);
            }
            hips = Vector3.Zero;
            int n = 0;
            for (int j = 0; j < Joints; j++)
                if (states[j] != JointTrackingState.NotTracked)
                {
                    hips += positions[j];
                    n++;
                }
            if (n == 0)
                return false;
            hips /= n;
            return Rotations.IsFinite(hips);
        }

        /// <summary>Greedy one-to-one matching, sensor by sensor: each view joins the nearest cluster (by hips,
        /// within MatchGate) that has no view of its sensor yet, closest pairs first; the rest start clusters.
        /// A cluster's centre only moves when a view of this sensor joins it, after which no other view of
        /// this sensor may join it, so the distances are computed once per sensor.</summary>
        private void Cluster()
        {
            _clusters = 0;
            float gate2 = _s.MatchGate * _s.MatchGate;
            var d2 = _viewToCluster;
            for (int k = 0; k < _sensors; k++)
            {
                int existing = _clusters;
                int first = k * MaxPerSensor;
                for (int b = 0; b < MaxPerSensor; b++)
                {
                    _joined[b] = false;
                    if (!_viewValid[first + b])
                        continue;
                    var hips = _viewHips[first + b];
                    for (int c = 0; c < existing; c++)
                        d2[b * existing + c] = Distance2(_centre[c], hips);
                }
                // Each view's nearest free cluster within the gate (ties: the later cluster), so a match costs a scan of
                // six row minima (ties: the later view), not of every pair: the pair the full scan would pick. A match
                // takes one cluster, so only the rows whose nearest it was look again.
                int open = 0;
                for (int b = 0; b < MaxPerSensor; b++)
                {
                    _rowCluster[b] = -1;
                    if (!_viewValid[first + b] || existing == 0)
                        continue;
                    RowMinimum(b, existing, k, gate2);
                    open++;
                }
                while (open > 0)
                {
                    int bestB = -1;
                    float best = gate2;
                    for (int b = 0; b < MaxPerSensor; b++)
                        if (_rowCluster[b] >= 0 && _rowBest[b] <= best)
                        {
                            best = _rowBest[b];
                            bestB = b;
                        }
                    if (bestB < 0)
                        break;
                    int bestC = _rowCluster[bestB];
                    int bestV = first + bestB;
                    _joined[bestB] = true;
                    _rowCluster[bestB] = -1;
                    open--;
                    _members[bestC * _sensors + k] = bestV;
                    _centre[bestC] = (_centre[bestC] * _memberCount[bestC] + _viewHips[bestV]) / (_memberCount[bestC] + 1);
                    _memberCount[bestC]++;
                    for (int b = 0; b < MaxPerSensor; b++)
                        if (_rowCluster[b] == bestC)
                            RowMinimum(b, existing, k, gate2);
                }
                for (int b = 0; b < MaxPerSensor; b++)
                {
                    int v = first + b;
                    if (!_viewValid[v] || _joined[b])
                        continue;
                    int c = _clusters++;
                    for (int i = 0; i < _sensors; i++)
                        _members[c * _sensors + i] = NoView;
                    _members[c * _sensors + k] = v;
                    _centre[c] = _viewHips[v];
                    _memberCount[c] = 1;
                }
            }
        }

        /// <summary>View first + b's nearest cluster (of the first <paramref name="existing"/>) without a view of sensor
        /// <paramref name="k"/>, within the gate, the later one on a tie; none is -1.</summary>
        private void RowMinimum(int b, int existing, int k, float gate2)
        {
            var d2 = _viewToCluster;
            int row = b * existing;
            int bestC = -1;
            float best = gate2;
            for (int c = 0; c < existing; c++)
            {
                if (_members[c * _sensors + k] != NoView)
                    continue;
                float d = d2[row + c];
                if (d <= best)
                {
                    best = d;
                    bestC = c;
                }
            }
            _rowCluster[b] = bestC;
            _rowBest[b] = best;
        }

        /// <summary>Clusters to living tracks: a sensor's tracking id seen before wins, then the nearest hips
        /// within TrackGate, greedily; the clusters left start new tracks while there is room for six.</summary>
        private void AssignTracks()
        {
            int clusters = _clusters;
            for (int c = 0; c < clusters; c++)
                _clusterTrack[c] = -1;
            Array.Clear(_trackTaken, 0, _trackTaken.Length);
            float gate2 = _s.TrackGate * _s.TrackGate;
            var cost = _trackCost;
            // Shared ids first (the least cost there is): a greedy loop over all pairs would take them one per pass in
            // this same order (track, then cluster, first free), so this pass gives the same matching without
            // rescanning every pair for each.
            for (int t = 0; t < _tracks.Length; t++)
            {
                _trackCluster[t] = -1;
                var track = _tracks[t];
                if (!track.Active)
                    continue;
                for (int c = 0; c < clusters; c++)
                {
                    if (_clusterTrack[c] >= 0 || !SharesId(c, track))
                        continue;
                    _clusterTrack[c] = t;
                    _trackCluster[t] = c;
                    _trackTaken[t] = true;
                    break;
                }
            }
            // Distances only for the tracks left: every cluster such a track shares an id with was taken above (clusters
            // are never given back), so the loop below never reads those pairs.
            for (int t = 0; t < _tracks.Length; t++)
            {
                var track = _tracks[t];
                if (!track.Active || _trackTaken[t])
                    continue;
                for (int c = 0; c < clusters; c++)
                    cost[t * clusters + c] = Distance2(track.LastHips, _centre[c]);
            }
            while (true)
            {
                int bestC = -1, bestT = -1;
                float best = float.MaxValue;
                for (int t = 0; t < _tracks.Length; t++)
                {
                    if (!_tracks[t].Active || _trackTaken[t])
                        continue;
                    for (int c = 0; c < clusters; c++)
                    {
                        if (_clusterTrack[c] >= 0)
                            continue;
                        float cc = cost[t * clusters + c];
                        if (cc > gate2 || cc >= best)
                            continue;
                        best = cc;
                        bestC = c;
                        bestT = t;
                    }
                }
                if (bestC < 0)
                    break;
                _clusterTrack[bestC] = bestT;
                _trackCluster[bestT] = bestC;
                _trackTaken[bestT] = true;
            }
            for (int c = 0; c < clusters; c++)
            {
                if (_clusterTrack[c] >= 0)
                    continue;
                for (int t = 0; t < _tracks.Length; t++)
                {
                    if (_tracks[t].Active)
                        continue;
                    _tracks[t].Start(_nextId++);
                    _clusterTrack[c] = t;
                    _trackCluster[t] = c;
                    break;
                }
            }
        }

        private bool SharesId(int c, FusedTrack track)
        {
            for (int k = 0; k < _sensors; k++)
            {
                int v = _members[c * _sensors + k];
                if (v != NoView && track.SensorIds[k] != 0 && _viewBody[v]!.TrackingId == track.SensorIds[k])
                    return true;
            }
            return false;
        }

        private void FuseBody(int c, FusedTrack track, Body fused, int index, FusedFrame output)
        {
            Orient(c, track);
            float bestView = -1f;
            _memberViews = 0;
            for (int k = 0; k < _sensors; k++)
            {
                int v = _members[c * _sensors + k];
                if (v == NoView)
                    continue;
                var view = _viewBody[v]!;
                bool swapped = _viewSwapped[v];
                int m = _memberViews++;
                _memberPositions[m] = _viewPositions[v];
                _memberStates[m] = view.States;
                _memberConfidences[m] = view.Confidences;
                _memberMap[m] = swapped ? s_opposite : s_same;
                _memberWeight[m] = _viewWeight[v];
                _memberDistance[m] = _viewDistance[v];
                _memberFacing[m] = _viewFacing[v];
                _memberBlend[m] = _blends == null ? 1f : MathF.Min(1f, MathF.Max(0.5f, _blends[k]));
                _memberSensor[m] = k;
                track.SensorIds[k] = view.TrackingId;
                fused.FaceDetected |= view.FaceDetected;
                if (_viewWeight[v] > bestView)
                {
                    bestView = _viewWeight[v];
                    fused.LeftHand = swapped ? view.RightHand : view.LeftHand;
                    fused.RightHand = swapped ? view.LeftHand : view.RightHand;
                }
            }
            fused.TrackingId = track.Id;
            fused.IsTracked = true;
            WeighMembers(track);
            if (_memberViews == 2)
                FuseTwo(track, fused, index, output);
            else
                for (int j = 0; j < Joints; j++)
                    FuseJoint(j, track, fused, index, output);
            ObserveNoise(c, track);
            if (_s.StabilizeBoneLengths)
                track.Stabilizer.Step(fused);

            // A person turns far less than 60° in a frame; a bigger jump is a labelling glitch, not a turn.
            if (ReferenceSpace.TryForward(fused, out var forward) && (track.Forward == Vector3.Zero || Vector3.Dot(forward, track.Forward) > 0.5f))
                track.Forward = forward;
            if (TryHips(fused.Positions, fused.States, out var hips))
                track.LastHips = hips;
            else
                track.LastHips = _centre[c];
            Array.Copy(fused.Positions, track.LastPositions, Joints);
            track.HasPositions = true;
        }

        /// <summary>Position weights: with <see cref="FusionSettings.MeasureNoise"/> and every member's noise measured
        /// for this person, inverse variance; otherwise the view and distance rules (they are priors, and the only
        /// weights before a sensor has watched the person for half a second).</summary>
        private void WeighMembers(FusedTrack track)
        {
            _measuredWeights = false;
            if (!_s.MeasureNoise)
            {
                for (int m = 0; m < _memberViews; m++)
                    _memberPrecision[m] = _memberWeight[m] * _memberDistance[m];
                return;
            }
            for (int m = 0; m < _memberViews; m++)
                JointDistances(m, track.Noise.DistanceShare(_memberSensor[m]));
            bool measured = _memberViews > 1;
            for (int m = 0; m < _memberViews && measured; m++)
                measured = track.Noise.TryPrecision(_memberSensor[m], _memberFacing[m], out _memberPrecision[m]);
            _measuredWeights = measured;
            // Measured precisions are as at the reference distance (FuseTwo and FuseJoint apply each joint's own);
            // until the current views are measured, the view rule. Either way a blended sample keeps BlendVariance of
            // its frames' noise variance, so its precision is that much higher.
            for (int m = 0; m < _memberViews; m++)
                _memberPrecision[m] = (measured ? _memberPrecision[m] : _memberWeight[m] * _memberDistance[m]) / _memberBlend[m];
        }

        /// <summary>Member <paramref name="m"/>'s distance weight at each of its joints' own distance from its sensor, as
        /// <see cref="FusionSettings.DistanceExponent"/> has it for the body's hips, clamped the same way; then, as far as
        /// its noise is measured to follow it across the body (<paramref name="share"/>), between the body's middle
        /// weight (share 0) and the joint's own (share 1).</summary>
        private void JointDistances(int m, float share)
        {
            var positions = _memberPositions[m];
            var scales = _memberJointRule[m];
            var sensor = _poses[_memberSensor[m]].Position;
            float reference2 = _s.ReferenceDistance * _s.ReferenceDistance;
            bool fourth = _s.DistanceExponent == 4f;
            for (int j = 0; j < Joints; j++)
            {
                float ratio2 = reference2 / MathF.Max(Distance2(positions[j], sensor), 1e-6f);
                float power = fourth ? ratio2 * ratio2 : MathF.Pow(ratio2, 0.5f * _s.DistanceExponent);
                // NaN (a joint not seen, at a non-finite position) weighs 1; it is never read.
                scales[j] = power >= 1f / 16f ? MathF.Min(4f, power) : power < 1f / 16f ? 1f / 16f : 1f;
            }
            var effective = _memberJointDistance[m];
            if (share == 1f)
            {
                Array.Copy(scales, effective, Joints);
                return;
            }
            float middle = (1f - share) * MeasuredNoise.Middle(scales, _memberMap[m]);
            for (int j = 0; j < Joints; j++)
                effective[j] = middle + share * scales[j];
        }

        /// <summary>Feeds this frame's members to the track's noise estimate, each as its sensor recorded it when the
        /// recorded frames are given (the same body by tracking id, labels mapped as the view's), else as aligned;
        /// sensors that did not see the person restart their differences.</summary>
        private void ObserveNoise(int c, FusedTrack track)
        {
            if (!_s.MeasureNoise)
                return;
            for (int k = 0; k < _sensors; k++)
                if (_members[c * _sensors + k] == NoView)
                    track.Noise.Miss(k);
            for (int m = 0; m < _memberViews; m++)
            {
                int k = _memberSensor[m];
                if (_recorded == null)
                {
                    track.Noise.Observe(k, _frames![k]!.Timestamp, _memberPositions[m], _memberStates[m], _memberMap[m], _memberFacing[m], _memberJointRule[m]);
                    continue;
                }
                var frame = _recorded[k];
                var body = frame?.FindBody(_viewBody[_members[c * _sensors + k]]!.TrackingId);
                if (body == null)
                {
                    track.Noise.Miss(k);
                    continue;
                }
                var positions = body.Positions;
                if (!_poseIsIdentity[k])
                {
                    var moved = _recordedMoved[k];
                    for (int j = 0; j < Joints; j++)
                        moved[j] = Vector3.Transform(positions[j], _poseMatrix[k]);
                    positions = moved;
                }
                track.Noise.Observe(k, frame!.Timestamp, positions, body.States, _memberMap[m], _memberFacing[m], _memberJointRule[m]);
            }
            track.Noise.EndFrame();
        }

        /// <summary>Decides which way the person faces, then each view's labelling and view weight. A new track
        /// trusts a sensor that sees the face (else the first sensor), as the SDK labels every body as if it
        /// faced its sensor; afterwards a view whose labelled forward opposes the track's is swapped back.</summary>
        private void Orient(int c, FusedTrack track)
        {
            int anchor = NoView;
            Vector3 anchorForward = Vector3.Zero;
            for (int k = 0; k < _sensors; k++)
            {
                int v = _members[c * _sensors + k];
                if (v == NoView)
                    continue;
                var view = _viewBody[v]!;
                _viewHasForward[v] = ReferenceSpace.TryForward(_viewPositions[v], view.States, out _viewForward[v]);
                if (anchor == NoView && view.FaceDetected && _viewHasForward[v])
                {
                    anchor = v;
                    anchorForward = _viewForward[v];
                }
            }
            if (track.Forward == Vector3.Zero)
            {
                if (anchor == NoView)
                    for (int k = 0; k < _sensors && anchor == NoView; k++)
                    {
                        int v = _members[c * _sensors + k];
                        if (v == NoView)
                            continue;
                        anchorForward = _viewHasForward[v] ? _viewForward[v] : ReferenceSpace.HorizontalDirection(_viewHips[v], _poses[k].Position);
                        anchor = v;
                    }
                track.Forward = anchorForward;
                track.Contradictions = 0;
            }
            else if (anchor != NoView)
            {
                // A sensor that sees the face sees the front, so its labels are right: three frames of
                // disagreement in a row mean the track's facing had gone wrong.
                track.Contradictions = Vector3.Dot(anchorForward, track.Forward) < 0f ? track.Contradictions + 1 : 0;
                if (track.Contradictions >= 3)
                {
                    track.Forward = anchorForward;
                    track.Contradictions = 0;
                }
            }
            var f = track.Forward;
            for (int k = 0; k < _sensors; k++)
            {
                int v = _members[c * _sensors + k];
                if (v == NoView)
                    continue;
                var toSensor = ReferenceSpace.HorizontalDirection(_viewHips[v], _poses[k].Position);
                float facing = f == Vector3.Zero ? 1f : Vector3.Dot(f, toSensor);
                _viewFacing[v] = facing;
                // Evidence for the labels as reported (positive) or swapped (negative), each in [-1, 1]: the
                // labelled forward against the person's, and which labelling sits nearer last frame's joints.
                float evidence = _viewHasForward[v] ? Vector3.Dot(_viewForward[v], f) : -facing;
                if (track.HasPositions)
                    evidence += SideContinuity.Evidence(_viewPositions[v], _viewBody[v]!.States, track.LastPositions);
                bool swap = evidence < -SwapMargin || (evidence <= SwapMargin && track.Swapped[k]);
                track.Swapped[k] = swap;
                _viewSwapped[v] = swap && f != Vector3.Zero;
                _viewWeight[v] = facing >= 0f
                    ? _s.SideWeight + (_s.FrontWeight - _s.SideWeight) * facing
                    : _s.SideWeight + (_s.BackWeight - _s.SideWeight) * -facing;
                // One distance per view (its hips): a body's joints are within about ±0.5 m of it, and the
                // weight is a noise model, not a measurement.
                float ratio = _s.ReferenceDistance / MathF.Max(MathF.Sqrt(Distance2(_viewHips[v], _poses[k].Position)), 1e-3f);
                float power = _s.DistanceExponent == 4f ? ratio * ratio * ratio * ratio : MathF.Pow(ratio, _s.DistanceExponent);
                _viewDistance[v] = MathF.Min(4f, MathF.Max(1f / 16f, power));
            }
        }

        // State weights: an Inferred candidate weighs InferredWeight against a Tracked one. Among candidates of one
        // state it cancels out of the weighted mean and median, so it is left out there: with InferredWeight 0 a
        // joint only Inferred candidates see still has weight (Tracked ones outvote them outright), never 0 / 0.

        private static int[] SideMap(bool swapped)
        {
            var map = new int[Joints];
            for (int j = 0; j < Joints; j++)
                map[j] = swapped ? (int)KinectV2Sides.Opposite((KinectV2Joint)j) : j;
            return map;
        }

        /// <summary>Below this much evidence either way a sensor keeps last frame's labelling.</summary>
        private const float SwapMargin = 0.25f;

        private void FuseJoint(int j, FusedTrack track, Body fused, int index, FusedFrame output)
        {
            int n = 0;
            bool anyTracked = false;
            for (int m = 0; m < _memberViews; m++)
            {
                int at = _memberMap[m][j];
                var state = _memberStates[m][at];
                if (state == JointTrackingState.NotTracked)
                    continue;
                var x = _memberPositions[m][at];
                if (!Rotations.IsFinite(x))
                    continue;
                bool isTracked = state == JointTrackingState.Tracked;
                anyTracked |= isTracked;
                float viewWeight = _memberWeight[m];
                _x[n] = x;
                float precision = _measuredWeights ? _memberPrecision[m] * _memberJointDistance[m][at] : _memberPrecision[m];
                _w[n] = precision;
                _p[n] = precision;
                _c[n] = MathF.Min(1f, _memberConfidences[m][at] * viewWeight);
                _k[n] = _memberSensor[m];
                _tracked[n] = isTracked;
                n++;
            }
            if (n == 0)
            {
                fused.Positions[j] = track.HasPositions ? track.LastPositions[j] : Vector3.Zero;
                fused.States[j] = JointTrackingState.NotTracked;
                fused.Confidences[j] = 0f;
                return;
            }
            if (anyTracked)
            {
                float inferred = _s.InferredWeight;
                for (int i = 0; i < n; i++)
                    if (!_tracked[i])
                        _w[i] *= inferred;
            }
            if (n > 1)
                Agree(n);
            var sum = Vector3.Zero;
            float total = 0f, miss = 1f;
            bool tracked = false;
            uint mask = 0;
            for (int i = 0; i < n; i++)
            {
                float w = _w[i];
                if (!(w > 0f))
                    continue;
                sum += _x[i] * w;
                total += w;
                miss *= 1f - _c[i];
                tracked |= _tracked[i];
                mask |= 1u << _k[i];
            }
            fused.Positions[j] = sum / total;
            fused.States[j] = tracked ? JointTrackingState.Tracked : JointTrackingState.Inferred;
            fused.Confidences[j] = 1f - miss;
            output.SetJointContributors(index, j, mask);
        }

        /// <summary><see cref="FuseJoint"/> and <see cref="Agree"/> for every joint of a person two sensors see (the
        /// usual case), with the candidates in locals. Two candidates need one distance: the weighted median is the
        /// heavier one (which then agrees with itself exactly) or, when they weigh the same, the midpoint, a quarter
        /// of the squared distance from each. The same rule as the general path, rounded differently.</summary>
        private void FuseTwo(FusedTrack track, Body fused, int index, FusedFrame output)
        {
            var positions0 = _memberPositions[0];
            var states0 = _memberStates[0];
            var confidences0 = _memberConfidences[0];
            var positions1 = _memberPositions[1];
            var states1 = _memberStates[1];
            var confidences1 = _memberConfidences[1];
            var map0 = _memberMap[0];
            var map1 = _memberMap[1];
            float view0 = _memberWeight[0], precision0 = _memberPrecision[0];
            float view1 = _memberWeight[1], precision1 = _memberPrecision[1];
            var distance0 = _memberJointDistance[0];
            var distance1 = _memberJointDistance[1];
            bool measured = _measuredWeights;
            uint bit0 = 1u << _memberSensor[0], bit1 = 1u << _memberSensor[1];
            float inferred = _s.InferredWeight, gate2 = _outlierGate2, fixedScale2 = _agreementScale2;
            var positions = fused.Positions;
            var states = fused.States;
            var confidences = fused.Confidences;
            var masks = output.JointMasks;
            int maskAt = index * Body.MaxJoints;
            uint bodyMask = 0;
            for (int j = 0; j < Joints; j++)
            {
                int at0 = map0[j], at1 = map1[j];
                var state0 = states0[at0];
                var state1 = states1[at1];
                var x0 = positions0[at0];
                var x1 = positions1[at1];
                bool has0 = state0 != JointTrackingState.NotTracked && Rotations.IsFinite(x0);
                bool has1 = state1 != JointTrackingState.NotTracked && Rotations.IsFinite(x1);
                if (!has0 || !has1)
                {
                    // One candidate is its own weighted mean and median, whatever its weight.
                    if (has0)
                    {
                        positions[j] = x0;
                        states[j] = state0;
                        confidences[j] = MathF.Min(1f, confidences0[at0] * view0);
                        masks[maskAt + j] = bit0;
                        bodyMask |= bit0;
                    }
                    else if (has1)
                    {
                        positions[j] = x1;
                        states[j] = state1;
                        confidences[j] = MathF.Min(1f, confidences1[at1] * view1);
                        masks[maskAt + j] = bit1;
                        bodyMask |= bit1;
                    }
                    else
                    {
                        positions[j] = track.HasPositions ? track.LastPositions[j] : Vector3.Zero;
                        states[j] = JointTrackingState.NotTracked;
                        confidences[j] = 0f;
                    }
                    continue;
                }
                bool t0 = state0 == JointTrackingState.Tracked, t1 = state1 == JointTrackingState.Tracked;
                // Measured: each joint's precision at its own distance, and agreement only discounting what the two
                // candidates' noise does not explain.
                float weight0 = precision0, weight1 = precision1, scale2 = fixedScale2;
                if (measured)
                {
                    weight0 *= distance0[at0];
                    weight1 *= distance1[at1];
                    scale2 = MathF.Max(scale2, MeasuredAgreement * ExpectedApart2(weight0, weight1));
                }
                // The state weight only matters between a Tracked and an Inferred candidate (see State weights, below).
                float w0 = t0 || !t1 ? weight0 : weight0 * inferred;
                float w1 = t1 || !t0 ? weight1 : weight1 * inferred;
                float c0 = MathF.Min(1f, confidences0[at0] * view0);
                float c1 = MathF.Min(1f, confidences1[at1] * view1);
                // (x² + y²) + z² as DistanceSquared rounds it, without its dot-product instruction (slow on the Zen
                // cores this is measured on, and on the critical path of every joint).
                var delta = x1 - x0;
                var square = delta * delta;
                float d2 = square.X + square.Y + square.Z;
                // frac: x1's share of the weighted mean, worked out straight from the weights and the distance, so
                // its division does not wait for the agreement's (a chain of two divisions per joint cost more
                // than everything else here).
                bool use0 = w0 > 0f, use1 = w1 > 0f;
                float frac = 0.5f;
                if (w0 != w1)
                {
                    // Beyond the gate the lighter one goes; the heavier is the median, so someone always agrees.
                    if (d2 > gate2)
                    {
                        if (w1 > w0)
                            use0 = false;
                        else
                            use1 = false;
                    }
                    else
                    {
                        // The lighter one's weight and confidence times agree = scale² / (scale² + d²).
                        float spread = scale2 + d2;
                        float agree = scale2 / spread;
                        if (w1 > w0)
                        {
                            c0 *= agree;
                            frac = w1 * spread / (w0 * scale2 + w1 * spread);
                        }
                        else
                        {
                            c1 *= agree;
                            frac = w1 * scale2 / (w0 * spread + w1 * scale2);
                        }
                    }
                }
                else
                {
                    float r2 = 0.25f * d2;
                    if (r2 > gate2)
                    {
                        // Nobody agrees with anybody: the first stays, with a quarter of its confidence.
                        use1 = false;
                        c0 *= 0.25f;
                    }
                    else
                    {
                        float agree = scale2 / (scale2 + r2);
                        c0 *= agree;
                        c1 *= agree;
                    }
                }
                if (use0 && use1)
                {
                    positions[j] = x0 + delta * frac;
                    states[j] = t0 | t1 ? JointTrackingState.Tracked : JointTrackingState.Inferred;
                    confidences[j] = 1f - (1f - c0) * (1f - c1);
                    masks[maskAt + j] = bit0 | bit1;
                    bodyMask |= bit0 | bit1;
                }
                else if (use1)
                {
                    positions[j] = x1;
                    states[j] = state1;
                    confidences[j] = c1;
                    masks[maskAt + j] = bit1;
                    bodyMask |= bit1;
                }
                else
                {
                    positions[j] = x0;
                    states[j] = state0;
                    confidences[j] = c0;
                    masks[maskAt + j] = bit0;
                    bodyMask |= bit0;
                }
            }
            output.AddBodyContributors(index, bodyMask);
        }

        /// <summary>Scales each candidate's weight (and confidence) by its agreement with the weighted median
        /// (per axis) and rejects those beyond OutlierGate; if that leaves none, the heaviest stays.</summary>
        private void Agree(int n)
        {
            Vector3 m;
            if (n == 2)
            {
                // Two candidates: the heavier one on every axis, or halfway when they weigh the same.
                float w0 = _w[0], w1 = _w[1];
                m = w0 > w1 ? _x[0] : w1 > w0 ? _x[1] : 0.5f * (_x[0] + _x[1]);
            }
            else
                m = new Vector3(WeightedMedian(n, 0), WeightedMedian(n, 1), WeightedMedian(n, 2));
            float gate2 = _outlierGate2;
            float scale2 = _agreementScale2;
            int heaviest = 0;
            bool any = false;
            for (int i = 0; i < n; i++)
            {
                if (_w[i] > _w[heaviest])
                    heaviest = i;
                float r2 = Vector3.DistanceSquared(_x[i], m);
                _r2[i] = r2;
                // Measured: a candidate lies about its own noise from the median of several.
                _scale2[i] = _measuredWeights ? MathF.Max(scale2, MeasuredAgreement * ExpectedApart2(_p[i], float.PositiveInfinity)) : scale2;
                // A candidate of weight 0 (InferredWeight 0) agreeing would leave nothing to average.
                if (!(r2 > gate2) && _w[i] > 0f)
                    any = true;
            }
            float keep = _w[heaviest], keepConfidence = _c[heaviest];
            for (int i = 0; i < n; i++)
            {
                float r2 = _r2[i];
                float a = r2 > gate2 ? 0f : 1f / (1f + r2 / _scale2[i]);
                _w[i] *= a;
                _c[i] *= a;
            }
            if (!any)
            {
                // Nobody agrees with anybody: keep the best-placed view, with a quarter of its confidence.
                _w[heaviest] = keep;
                _c[heaviest] = 0.25f * keepConfidence;
            }
        }

        /// <summary>The squared distance (m²) two samples of measured precisions <paramref name="p0"/> and <paramref name="p1"/>
        /// lie apart on average: 1 / p is a sample's noise as <see cref="MeasuredNoise"/> measures it, the summed
        /// variance of a second difference over three axes, 18σ², of which a position has 3σ².</summary>
        private static float ExpectedApart2(float p0, float p1) => (1f / p0 + 1f / p1) / 6f;

        /// <summary>Three or more candidates (two are handled in <see cref="Agree"/>).</summary>
        private float WeightedMedian(int n, int axis)
        {
            float total = 0f;
            for (int i = 0; i < n; i++)
            {
                float value = axis == 0 ? _x[i].X : axis == 1 ? _x[i].Y : _x[i].Z;
                int at = i;
                while (at > 0 && _sortValue[at - 1] > value)
                {
                    _sortValue[at] = _sortValue[at - 1];
                    _sortWeight[at] = _sortWeight[at - 1];
                    at--;
                }
                _sortValue[at] = value;
                _sortWeight[at] = _w[i];
                total += _w[i];
            }
            float half = 0.5f * total, cumulative = 0f;
            for (int i = 0; i < n; i++)
            {
                cumulative += _sortWeight[i];
                if (cumulative > half * (1f + 1e-6f))
                    return _sortValue[i];
                if (cumulative >= half * (1f - 1e-6f))
                    return i + 1 < n ? 0.5f * (_sortValue[i] + _sortValue[i + 1]) : _sortValue[i];
            }
            return _sortValue[n - 1];
        }
    }
}
