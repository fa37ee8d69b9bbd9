// The numbers behind the weighted fusion policy: gates, weights and the face-vote window.
using System;

namespace KinectMocap
{
    /// <summary>Metres, weights in [0, 1]. <see cref="SensorFusion"/> copies the values when it is built.</summary>
    [Serializable]
    public sealed class FusionSettings
    {
        /// <summary>Two sensors' bodies are the same person when their hips (SpineBase, in the reference space)
        /// are at most this far apart: 0.5 m, about a torso's width plus calibration error.</summary>
        public float MatchGate = 0.5f;

        /// <summary>A fused person carries on from the last frame when their hips moved at most this far: 0.5 m.</summary>
        public float TrackGate = 0.5f;

        /// <summary>Frames a fused person may go unseen before their state (facing, bone lengths) is dropped: 15 (0.5 s).</summary>
        public int TrackMemoryFrames = 15;

        /// <summary>Weight of an Inferred joint against a Tracked one (1), in [0, 1]. The sensor model gives Inferred
        /// joints three times the noise, so inverse variance suggests 1/9; 0.15 keeps a little more of them. It only
        /// weighs Inferred candidates against Tracked ones: a joint that only Inferred candidates see weighs them as
        /// if they were Tracked (as any weight above 0 would), so 0 means Tracked candidates outvote them outright.</summary>
        public float InferredWeight = 0.15f;

        /// <summary>Weigh each sensor's joints by the inverse of its noise as measured on this person
        /// (<c>MeasuredNoise</c>: its limb joints' frame-to-frame jerk beyond the motion the other sensors see, filed
        /// by the view it was seen from, front to back in five bins, each joint at its own distance as far as the
        /// noise is measured to grow with it, on its recorded frames when the caller passes them, as
        /// <see cref="RecordingFusion"/> and the hub do); with measured weights the agreement scale follows the noise.
        /// Until every sensor's current view has been measured for about half a second, the view and distance
        /// weights below. In both, a sample blended between two frames weighs 1 / its share of a frame's noise more
        /// (<see cref="AlignedStream.BlendVariance"/>). Default true: 0.98–1.04× inverse-variance fusion on seven clips at 90° and 180° with known poses
        /// and clocks, equal noise and noise growing side-on and from behind, and 0.97–1.03× in
        /// <c>evaluate --sensors 2</c> where the clock estimate is within 10 ms (Documentation~/fusion.md, "Against
        /// the ideal"); the view rule alone is 1.0–1.37×.
        /// False: the view rule always. CLI: <c>--weights measured</c> (default) or <c>view</c>.</summary>
        public bool MeasureNoise = true;

        /// <summary>View weights: a sensor the person faces, one that sees them side-on, one that sees their back.
        /// Between these the weight follows the cosine of the angle between facing and the direction to the sensor.</summary>
        public float FrontWeight = 1f;

        public float SideWeight = 0.6f;

        public float BackWeight = 0.3f;

        /// <summary>Distance (m) from the sensor (of the body's hips) at which the distance weight is 1; the weight goes as
        /// (ReferenceDistance / d)^<see cref="DistanceExponent"/>, clamped to [1/16, 4].</summary>
        public float ReferenceDistance = 2f;

        /// <summary>4: Kinect depth noise σ grows about with d², so the variance with d⁴.</summary>
        public float DistanceExponent = 4f;

        /// <summary>A joint this far (m) from the weighted median of all sensors' positions has its weight halved:
        /// 0.05 m (weights follow 1 / (1 + (r / scale)²)).</summary>
        public float AgreementScale = 0.05f;

        /// <summary>A joint farther than this (m) from the weighted median is rejected: 0.3 m.</summary>
        public float OutlierGate = 0.3f;

        /// <summary>Hold every fused segment at its running median length (<see cref="BoneLengthStabilizer"/>).</summary>
        public bool StabilizeBoneLengths = true;

        /// <summary>Frames of face flags the face vote counts: 8, as MotionCatcher.</summary>
        public int FaceVoteWindow = 8;

        /// <summary>A copy after checking every value; throws ArgumentOutOfRangeException naming the field.</summary>
        public FusionSettings Validated()
        {
            Check(MatchGate > 0f && MatchGate <= 5f, nameof(MatchGate), "must be in (0, 5] m");
            Check(TrackGate > 0f && TrackGate <= 5f, nameof(TrackGate), "must be in (0, 5] m");
            Check(TrackMemoryFrames >= 0 && TrackMemoryFrames <= 10_000, nameof(TrackMemoryFrames), "must be in [0, 10000]");
            Check(InferredWeight >= 0f && InferredWeight <= 1f, nameof(InferredWeight), "must be in [0, 1]");
            Check(FrontWeight > 0f && FrontWeight <= 1f, nameof(FrontWeight), "must be in (0, 1]");
            Check(SideWeight > 0f && SideWeight <= 1f, nameof(SideWeight), "must be in (0, 1]");
            Check(BackWeight > 0f && BackWeight <= 1f, nameof(BackWeight), "must be in (0, 1]");
            Check(ReferenceDistance > 0f && ReferenceDistance <= 10f, nameof(ReferenceDistance), "must be in (0, 10] m");
            Check(DistanceExponent >= 0f && DistanceExponent <= 8f, nameof(DistanceExponent), "must be in [0, 8]");
            Check(AgreementScale > 0f && AgreementScale <= 1f, nameof(AgreementScale), "must be in (0, 1] m");
            Check(OutlierGate > 0f && OutlierGate <= 5f, nameof(OutlierGate), "must be in (0, 5] m");
            Check(FaceVoteWindow >= 1 && FaceVoteWindow <= 64, nameof(FaceVoteWindow), "must be in [1, 64] frames");
            return (FusionSettings)MemberwiseClone();
        }

        private static void Check(bool ok, string field, string problem)
        {
            if (!ok)
                throw new ArgumentOutOfRangeException(field, "FusionSettings." + field + " " + problem);
        }
    }
}
