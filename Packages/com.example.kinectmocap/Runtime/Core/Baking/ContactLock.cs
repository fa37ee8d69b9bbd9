// Contact lock: while a foot is planted its ankle is held on the floor plane, at one spot as long as
// it stays within a slack of it, first by moving the whole body horizontally (which bends no limb),
// then by bending the leg with a two-bone solve for what is left (two planted feet that drift apart),
// blending in and out at the contacts' ends.
using System;
using System.Numerics;

namespace KinectMocap
{
    internal static class ContactLock
    {
        /// <summary>The farthest the lock moves an ankle (metres). A planted foot slides by sensor noise
        /// and filtering, a few centimetres; a foot farther than this from its spot is moving (lifting
        /// off, landing) and is let go of rather than dragged back.</summary>
        public const float MaxCorrection = 0.15f;

        /// <summary>Height above the floor (metres) below which a foot out of contact is held back,
        /// partly, against the body's move.</summary>
        public const float KeepBackHeight = 0.06f;

        /// <summary>Holds each foot (index 0 left, 1 right) on the frames where its
        /// <paramref name="contacts"/> entry is set; frames where neither is set are not touched.</summary>
        /// <remarks>Each contact's spot is the mean horizontal ankle position over the contact, weighted
        /// like the lock, so the body moves as little as it can. The ankle is held there while it stays
        /// within <paramref name="slack"/> metres of it; where the solved ankle goes farther (a foot
        /// pivoting through a turn, the sensor's slow drift over a long stance, the ankle rolling forward
        /// as the heel lifts) the held point is dragged along behind it at that distance, once forwards
        /// and once backwards through the contact, and the two are averaged, so the correction never
        /// exceeds the slack and a still foot (noise smaller than the slack) is held on one spot exactly as
        /// before. A foot's correction (its held point less its ankle, times the lock's weight) is at most
        /// <see cref="MaxCorrection"/>. The lock's weight
        /// rises over the first <paramref name="blendFrames"/> frames of a contact and falls over its
        /// last ones (smoothstep), so the foot eases on and off the spot rather than jumping.
        /// The whole pose is moved horizontally by the planted feet's corrections, averaged by weight
        /// (one foot planted: its whole correction, so no leg bends), and the legs are bent by a
        /// two-bone solve only for each foot's remainder. Moving the body changes no bone's rotation,
        /// so it costs no limb direction: in real walking the ankle rolls forward as the heel lifts,
        /// and bending the leg to hold it still cost thigh and shin direction. Only horizontal
        /// positions change: every foot is exactly as high above the floor as it was.</remarks>
        public static void Apply(HumanoidPose[] poses, bool[][] contacts, RetargetSolver solver, int blendFrames, float slack = float.PositiveInfinity)
        {
            if (!(slack > 0f))
                throw new ArgumentOutOfRangeException(nameof(slack), slack, "the foot lock slack (BakeSettings.FootLockSlackMetres) must be > 0 m");
            int n = poses.Length;
            int b = Math.Max(0, blendFrames);
            var weight = new float[2][];
            var wanted = new Vector2[2][];
            for (int side = 0; side < 2; side++)
            {
                weight[side] = new float[n];
                wanted[side] = new Vector2[n];
                if (Solves(solver, side))
                    Corrections(poses, contacts[side], Bones(side).Foot, b, slack, weight[side], wanted[side]);
            }
            for (int i = 0; i < n; i++)
            {
                float w0 = weight[0][i], w1 = weight[1][i];
                if (!(w0 > 0f) && !(w1 > 0f))
                    continue;
                // The body's share: the feet's corrections averaged by weight (a foot's correction already
                // carries its weight, so a lone foot blending in or out moves the body by all of it).
                // With both feet down the body follows the straighter leg more: a straight leg needs a large
                // knee bend to shorten by a centimetre, a bent one a small turn.
                float s0 = w0 * Stiffness(poses[i], 0), s1 = w1 * Stiffness(poses[i], 1);
                var shift = (wanted[0][i] * s0 + wanted[1][i] * s1) / (s0 + s1);
                // A foot out of contact but near the floor (landing, or its toes still down at toe-off) is
                // held back against the body's move, fully on the floor, not at all from KeepBackHeight up.
                var keepBack = new float[2];
                for (int side = 0; side < 2; side++)
                    if (!(weight[side][i] > 0f) && Solves(solver, side))
                    {
                        float x = Math.Clamp(FootGrounding.FootHeight(poses[i], solver, side) / KeepBackHeight, 0f, 1f);
                        keepBack[side] = 1f - x * x * (3f - 2f * x);
                    }
                Shift(poses[i], solver, shift);
                for (int side = 0; side < 2; side++)
                {
                    if (weight[side][i] > 0f && wanted[side][i] != shift)
                        Hold(poses[i], solver, side, wanted[side][i] - shift);
                    else if (keepBack[side] > 0f && shift != Vector2.Zero)
                        Hold(poses[i], solver, side, -shift * keepBack[side]);
                }
            }
        }

        /// <summary>How hard the leg of <paramref name="side"/> is to shorten or lengthen by bending:
        /// 1 / sin of the knee's bend (thigh against shin direction), at most 20 (a straight leg).</summary>
        private static float Stiffness(HumanoidPose pose, int side)
        {
            var (upper, lower, foot, _) = Bones(side);
            var p = pose.WorldPositions;
            var thigh = p[(int)lower] - p[(int)upper];
            var shin = p[(int)foot] - p[(int)lower];
            float lengths = thigh.Length() * shin.Length();
            if (!(lengths > 0f))
                return 1f;
            float sin = Vector3.Cross(thigh, shin).Length() / lengths;
            return 1f / MathF.Max(sin, 0.05f);
        }

        private static bool Solves(RetargetSolver solver, int side)
        {
            var (upper, lower, foot, _) = Bones(side);
            return solver.Solves(upper) && solver.Solves(lower) && solver.Solves(foot);
        }

        private static (HumanBone Upper, HumanBone Lower, HumanBone Foot, HumanBone Toes) Bones(int side) => side == 0
            ? (HumanBone.LeftUpperLeg, HumanBone.LeftLowerLeg, HumanBone.LeftFoot, HumanBone.LeftToes)
            : (HumanBone.RightUpperLeg, HumanBone.RightLowerLeg, HumanBone.RightFoot, HumanBone.RightToes);

        /// <summary>Per frame of each contact of one foot, the lock's weight and the horizontal move (x, z)
        /// of the ankle it asks for (weight times held point less ankle, at most MaxCorrection).</summary>
        private static void Corrections(HumanoidPose[] poses, bool[] contact, HumanBone foot, int b, float slack, float[] weight, Vector2[] wanted)
        {
            for (int s = 0; s < contact.Length;)
            {
                if (!contact[s])
                {
                    s++;
                    continue;
                }
                int e = s;
                while (e + 1 < contact.Length && contact[e + 1])
                    e++;
                var spot = Vector2.Zero;
                float total = 0f;
                for (int i = s; i <= e; i++)
                {
                    float w = Weight(i, s, e, b);
                    spot += Horizontal(poses[i].WorldPositions[(int)foot]) * w;
                    total += w;
                }
                spot /= total;
                var held = HeldPoints(poses, foot, s, e, spot, slack);
                for (int i = s; i <= e; i++)
                {
                    float w = Weight(i, s, e, b);
                    var c = held[i - s] - Horizontal(poses[i].WorldPositions[(int)foot]);
                    float length = c.Length();
                    if (length > MaxCorrection)
                        w *= MaxCorrection / length;
                    weight[i] = w;
                    wanted[i] = c * w;
                }
                s = e + 1;
            }
        }

        /// <summary>Per frame of the contact [s, e], where its ankle is held (x, z): the spot, dragged along
        /// behind the ankle wherever the ankle is farther than <paramref name="slack"/> from it, forwards
        /// through the contact and backwards, averaged (so neither end is favoured).</summary>
        private static Vector2[] HeldPoints(HumanoidPose[] poses, HumanBone foot, int s, int e, Vector2 spot, float slack)
        {
            int n = e - s + 1;
            var forward = new Vector2[n];
            var backward = new Vector2[n];
            var held = spot;
            for (int i = 0; i < n; i++)
                forward[i] = held = WithinSlack(Horizontal(poses[s + i].WorldPositions[(int)foot]), held, slack);
            held = spot;
            for (int i = n - 1; i >= 0; i--)
                backward[i] = held = WithinSlack(Horizontal(poses[s + i].WorldPositions[(int)foot]), held, slack);
            for (int i = 0; i < n; i++)
                forward[i] = (forward[i] + backward[i]) * 0.5f;
            return forward;
        }

        /// <summary><paramref name="held"/>, or where it is pulled to, <paramref name="slack"/> from the ankle, when farther.</summary>
        private static Vector2 WithinSlack(Vector2 ankle, Vector2 held, float slack)
        {
            var d = held - ankle;
            float length = d.Length();
            return length > slack ? ankle + d * (slack / length) : held;
        }

        private static Vector2 Horizontal(Vector3 p) => new Vector2(p.X, p.Z);

        /// <summary>The lock's weight at frame i of the contact [s, e]: smoothstep up over the first b + 1
        /// frames and down over the last b + 1, 1 between (never 0 inside a contact).</summary>
        private static float Weight(int i, int s, int e, int b)
        {
            float x = MathF.Min(1f, MathF.Min(i - s + 1, e - i + 1) / (float)(b + 1));
            return x * x * (3f - 2f * x);
        }

        /// <summary>Moves the whole pose by (x, z) metres horizontally.</summary>
        private static void Shift(HumanoidPose pose, RetargetSolver solver, Vector2 d)
        {
            if (d == Vector2.Zero)
                return;
            var move = new Vector3(d.X, 0f, d.Y);
            pose.HipsPosition += move;
            foreach (var bone in solver.SolvedBones)
                pose.WorldPositions[(int)bone] += move;
        }

        /// <summary>Moves one ankle horizontally by <paramref name="move"/> (x, z) with a two-bone solve of
        /// thigh and shin, the foot keeping its world rotation.</summary>
        private static void Hold(HumanoidPose pose, RetargetSolver solver, int side, Vector2 move)
        {
            var (upper, lower, foot, toes) = Bones(side);
            var positions = pose.WorldPositions;
            var worlds = pose.WorldRotations;
            var locals = pose.LocalRotations;
            var hip = positions[(int)upper];
            var knee = positions[(int)lower];
            var ankle = positions[(int)foot];
            var target = new Vector3(ankle.X + move.X, ankle.Y, ankle.Z + move.Y);
            // A straight knee bends the way the toes point, as knees do.
            var hint = solver.Solves(toes) ? positions[(int)toes] - ankle : knee - hip;
            if (!TwoBoneIk.Solve(hip, knee, ankle, target, hint, out var upperDelta, out var lowerDelta, out _, out _))
                return;
            var footWorld = worlds[(int)foot];
            var upperWorld = Quaternion.Normalize(upperDelta * worlds[(int)upper]);
            locals[(int)upper] = Quaternion.Normalize(Quaternion.Conjugate(solver.ParentFrame(pose, upper)) * upperWorld);
            worlds[(int)upper] = upperWorld;
            var lowerWorld = Quaternion.Normalize(lowerDelta * worlds[(int)lower]);
            locals[(int)lower] = Quaternion.Normalize(Quaternion.Conjugate(solver.ParentFrame(pose, lower)) * lowerWorld);
            worlds[(int)lower] = lowerWorld;
            // The foot keeps its world rotation, so its toes stay as high as they were.
            locals[(int)foot] = Quaternion.Normalize(Quaternion.Conjugate(solver.ParentFrame(pose, foot)) * footWorld);
            solver.UpdateWorld(pose);
        }
    }
}
