// Azure Kinect Body Tracking's 32 joints read as Kinect v2's 25, by meaning, so one retarget
// setup serves both sensors. Positions stay in capture space; no joint is synthesised.
using System;

namespace KinectMocap
{
    public static class AzureKinectMapping
    {
        // Indexed by KinectV2Joint. Every name that exists in both sets maps to itself. The spine:
        // - SpineBase <- Pelvis, SpineMid <- SpineNavel: same places (hip centre, mid-spine).
        // - Neck <- Neck, Head <- Head: Azure's Neck sits at the base of the neck like Kinect's Neck
        //   sits on it, and keeping it keeps SpineShoulder -> Neck -> Head a chain of two real,
        //   non-zero segments (mapping SpineShoulder to Neck as well would collapse the neck bone).
        // - SpineShoulder <- SpineChest: Kinect's SpineShoulder is the joint the shoulders and the
        //   neck hang from; in Azure that role is SpineChest's (clavicles and Neck hang from it), so
        //   every Kinect parent maps to an Azure ancestor of its child's source and
        //   SpineMid -> SpineShoulder stays along the spine. The cost: SpineChest sits lower than
        //   Kinect's SpineShoulder (chest, not shoulder height), so SpineShoulder -> Shoulder rises
        //   outwards (a constant shrug offset on the clavicle bones) and SpineShoulder -> Neck is
        //   longer. A solver that knows the source is Azure should use the clavicles for the
        //   shoulder bones (it does, from slots 25..31). Azure's clavicles, nose, eyes and ears have no Kinect v2 counterpart: they travel in slots
        //   25..31 (AzureKinectExtras) and the solver uses them where present.
        private static readonly int[] s_sources =
        {
            (int)AzureKinectJoint.Pelvis,        // SpineBase
            (int)AzureKinectJoint.SpineNavel,    // SpineMid
            (int)AzureKinectJoint.Neck,          // Neck
            (int)AzureKinectJoint.Head,          // Head
            (int)AzureKinectJoint.ShoulderLeft,  // ShoulderLeft
            (int)AzureKinectJoint.ElbowLeft,     // ElbowLeft
            (int)AzureKinectJoint.WristLeft,     // WristLeft
            (int)AzureKinectJoint.HandLeft,      // HandLeft
            (int)AzureKinectJoint.ShoulderRight, // ShoulderRight
            (int)AzureKinectJoint.ElbowRight,    // ElbowRight
            (int)AzureKinectJoint.WristRight,    // WristRight
            (int)AzureKinectJoint.HandRight,     // HandRight
            (int)AzureKinectJoint.HipLeft,       // HipLeft
            (int)AzureKinectJoint.KneeLeft,      // KneeLeft
            (int)AzureKinectJoint.AnkleLeft,     // AnkleLeft
            (int)AzureKinectJoint.FootLeft,      // FootLeft
            (int)AzureKinectJoint.HipRight,      // HipRight
            (int)AzureKinectJoint.KneeRight,     // KneeRight
            (int)AzureKinectJoint.AnkleRight,    // AnkleRight
            (int)AzureKinectJoint.FootRight,     // FootRight
            (int)AzureKinectJoint.SpineChest,    // SpineShoulder
            (int)AzureKinectJoint.HandTipLeft,   // HandTipLeft
            (int)AzureKinectJoint.ThumbLeft,     // ThumbLeft
            (int)AzureKinectJoint.HandTipRight,  // HandTipRight
            (int)AzureKinectJoint.ThumbRight,    // ThumbRight
        };

        private static readonly int[] s_extraSources = BuildExtraSources();

        /// <summary>Kinect v2's joint count (25).</summary>
        public const int KinectV2JointCount = 25;

        /// <summary>The Azure joint whose data stands for this Kinect v2 joint.</summary>
        public static AzureKinectJoint SourceOf(KinectV2Joint joint)
        {
            int i = (int)joint;
            if ((uint)i >= KinectV2JointCount)
                throw new ArgumentOutOfRangeException(nameof(joint), $"{i} is not a Kinect v2 joint (0..24)");
            return (AzureKinectJoint)s_sources[i];
        }

        /// <summary>The inverse of <see cref="ToKinectV2"/>: a Kinect v2 body with the extras in slots
        /// 25..31 back into Azure order (positions, states, confidences; orientations cleared). Every
        /// Azure joint has exactly one slot, so nothing is lost. Allocates nothing.</summary>
        public static void FromKinectV2WithExtras(Body kinect, Body azure)
        {
            if (kinect == null)
                throw new ArgumentNullException(nameof(kinect));
            if (azure == null)
                throw new ArgumentNullException(nameof(azure));
            if (ReferenceEquals(azure, kinect))
                throw new ArgumentException("the Kinect v2 and Azure bodies must be different objects", nameof(azure));
            azure.TrackingId = kinect.TrackingId;
            azure.IsTracked = kinect.IsTracked;
            azure.LeftHand = kinect.LeftHand;
            azure.RightHand = kinect.RightHand;
            azure.FaceDetected = kinect.FaceDetected;
            azure.HasOrientations = false;
            for (int k = 0; k < Body.MaxJoints; k++)
            {
                int a = k < KinectV2JointCount ? s_sources[k] : s_extraSources[k - KinectV2JointCount];
                azure.Positions[a] = kinect.Positions[k];
                azure.States[a] = kinect.States[k];
                azure.Confidences[a] = kinect.Confidences[k];
            }
            Array.Clear(azure.Orientations, 0, Body.MaxJoints);
        }

        private static int[] BuildExtraSources()
        {
            var sources = new int[AzureKinectExtras.Count];
            for (int e = 0; e < sources.Length; e++)
                sources[e] = (int)AzureKinectExtras.SourceOf((KinectV2Joint)(AzureKinectExtras.First + e));
            return sources;
        }

        /// <summary>Azure's confidence level (k4abt_joint_confidence_level_t: None 0, Low 1, Medium 2,
        /// High 3) as a tracking state: NotTracked, Inferred (Low is a predicted, occluded joint),
        /// Tracked, Tracked.</summary>
        public static JointTrackingState FromAzureConfidence(int level)
        {
            switch (level)
            {
                case 0:
                    return JointTrackingState.NotTracked;
                case 1:
                    return JointTrackingState.Inferred;
                case 2:
                case 3:
                    return JointTrackingState.Tracked;
                default:
                    throw new ArgumentOutOfRangeException(nameof(level), $"Azure Kinect confidence level {level} is not 0..3");
            }
        }

        /// <summary>Fills <paramref name="kinect"/> with <paramref name="azure"/>'s frame read as Kinect v2:
        /// timestamp, floor, sensor and every body mapped (<see cref="ToKinectV2(Body, Body)"/>), nothing else.
        /// Allocates nothing once <paramref name="kinect"/> has storage for the bodies; two different frames.</summary>
        public static void ToKinectV2(BodyFrame azure, BodyFrame kinect)
        {
            if (azure == null)
                throw new ArgumentNullException(nameof(azure));
            if (kinect == null)
                throw new ArgumentNullException(nameof(kinect));
            if (ReferenceEquals(azure, kinect))
                throw new ArgumentException("the Azure and Kinect v2 frames must be different objects", nameof(kinect));
            kinect.Clear();
            kinect.JointSet = JointSets.KinectV2;
            kinect.Timestamp = azure.Timestamp;
            kinect.FloorPlane = azure.FloorPlane;
            kinect.SensorId = azure.SensorId;
            for (int b = 0; b < azure.BodyCount; b++)
                ToKinectV2(azure.Bodies[b], kinect.AddBody());
        }

        /// <summary>Fills <paramref name="kinect"/> (Kinect v2 joint order) from <paramref name="azure"/>
        /// (Azure order): positions, states and confidences per joint, plus the body's id, tracking,
        /// hand and face flags. Orientations are cleared and HasOrientations is false, because Azure's
        /// joint frames do not follow Kinect v2's (+Y along the bone from the parent). Slots 25..31 take
        /// the seven Azure joints Kinect v2 lacks (<see cref="AzureKinectExtras"/>: clavicles, nose,
        /// eyes, ears), which the solver uses for the shoulders and the head's full rotation.
        /// Allocates nothing; the two bodies must be different objects.</summary>
        public static void ToKinectV2(Body azure, Body kinect)
        {
            if (azure == null)
                throw new ArgumentNullException(nameof(azure));
            if (kinect == null)
                throw new ArgumentNullException(nameof(kinect));
            // In place, SpineShoulder would read SpineChest's slot (2) after Neck had overwritten it.
            if (ReferenceEquals(azure, kinect))
                throw new ArgumentException("the Azure and Kinect v2 bodies must be different objects", nameof(kinect));
            kinect.TrackingId = azure.TrackingId;
            kinect.IsTracked = azure.IsTracked;
            kinect.LeftHand = azure.LeftHand;
            kinect.RightHand = azure.RightHand;
            kinect.FaceDetected = azure.FaceDetected;
            kinect.HasOrientations = false;
            var fromPositions = azure.Positions;
            var fromStates = azure.States;
            var fromConfidences = azure.Confidences;
            var toPositions = kinect.Positions;
            var toStates = kinect.States;
            var toConfidences = kinect.Confidences;
            for (int k = 0; k < KinectV2JointCount; k++)
            {
                int a = s_sources[k];
                toPositions[k] = fromPositions[a];
                toStates[k] = fromStates[a];
                toConfidences[k] = fromConfidences[a];
            }
            for (int e = 0; e < AzureKinectExtras.Count; e++)
            {
                int k = AzureKinectExtras.First + e;
                int a = s_extraSources[e];
                toPositions[k] = fromPositions[a];
                toStates[k] = fromStates[a];
                toConfidences[k] = fromConfidences[a];
            }
            Array.Clear(kinect.Orientations, 0, Body.MaxJoints);
        }
    }
}
