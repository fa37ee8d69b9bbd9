// Seeded bulk and hand-worked tests of Rotations, the edges included (parallel, antiparallel,
// nearly antiparallel, zero-length, 1e-5 m, axis-aligned, non-normalised), against double references.
using System;
using System.Numerics;
using NUnit.Framework;
using static KinectMocap.Tests.ReferenceMath;

namespace KinectMocap.Tests
{
    public sealed class RotationsTests
    {
        private const int Cases = 10_000;
        private const double Sqrt2Over2 = 0.70710678118654752;

        /// <summary>A pair of directions of one of eight kinds, cycling with <paramref name="i"/>.</summary>
        private static void RandomPair(Random rng, int i, out Vector3 from, out Vector3 to)
        {
            from = RandomVector(rng);
            float len = RandomLength(rng);
            double tilt = Math.Pow(10, -7 + 3 * rng.NextDouble()); // 1e-7 .. 1e-4 rad
            switch (i % 8)
            {
                case 0:
                    to = RandomVector(rng);
                    break;
                case 1:
                    to = Vector3.Normalize(from) * len; // parallel (to float rounding)
                    break;
                case 2:
                    to = -Vector3.Normalize(from) * len; // antiparallel
                    break;
                case 3:
                    to = Tilt(-Vector3.Normalize(from) * len, tilt, rng); // within 1e-4 rad of antiparallel
                    break;
                case 4:
                    to = Tilt(Vector3.Normalize(from) * len, tilt, rng); // within 1e-4 rad of parallel
                    break;
                case 5:
                    from = RandomUnit(rng) * 1e-5f; // 10 µm segments
                    to = RandomUnit(rng) * 1e-5f;
                    break;
                case 6:
                    from = RandomAxis(rng) * len;
                    to = RandomAxis(rng) * RandomLength(rng); // parallel, antiparallel or perpendicular axes
                    break;
                default:
                    from = RandomAxis(rng) * len;
                    to = Tilt(-from, tilt, rng);
                    break;
            }
        }

        [Test]
        public void FromTo_MapsFromOntoTo_ByTheMinimalRotation_Bulk()
        {
            var rng = new Random(1001);
            for (int i = 0; i < Cases; i++)
            {
                RandomPair(rng, i, out var from, out var to);
                var q = Rotations.FromTo(from, to);
                string at = $"case {i}: from {from:R} to {to:R} gave {q:R}";
                Assert.That(Rotations.IsFinite(q), Is.True, at);
                Assert.That(Length(q), Is.EqualTo(1.0).Within(1e-6), at);
                Assert.That(AngleAfterRotation(q, from, to), Is.LessThan(1e-5), at);
                // Minimal: it turns by exactly the angle between the two, about an axis perpendicular
                // to both (the vector part is sin(θ/2) times the axis, so check it unnormalised).
                double between = Angle(from, to);
                Assert.That(RotationAngle(q), Is.EqualTo(between).Within(1e-5), at);
                var v = new Vector3(q.X, q.Y, q.Z);
                Assert.That(Math.Abs(Dot(v, from)) / Length(from), Is.LessThan(1e-6), at);
                Assert.That(Math.Abs(Dot(v, to)) / Length(to), Is.LessThan(1e-6), at);
            }
        }

        [Test]
        public void FromToTimesWithKnownLength_IsTheMinimalRotationThenTheRightFactor_Bulk()
        {
            // The solver's from-to takes |from| as given (a rest vector turned by unit rotations) and composes a
            // right factor; the same eight kinds of pair as FromTo, the length worked out in double, not by the
            // code under test. Taking the right factor off again must leave the minimal rotation.
            var rng = new Random(1003);
            for (int i = 0; i < Cases; i++)
            {
                RandomPair(rng, i, out var from, out var to);
                var right = Quaternion.Normalize(new Quaternion((float)(rng.NextDouble() - 0.5), (float)(rng.NextDouble() - 0.5), (float)(rng.NextDouble() - 0.5), (float)(rng.NextDouble() - 0.5)));
                var product = Rotations.FromToTimes(from, (float)Length(from), to, right);
                var q = product * Quaternion.Conjugate(right);
                string at = $"case {i}: from {from:R} to {to:R} gave {product:R}";
                Assert.That(Rotations.IsFinite(product), Is.True, at);
                if (!(Length(from) > 1e-6) || !(Length(to) > 1e-6))
                {
                    Assert.That(Quaternion.Dot(product, right), Is.EqualTo(1f).Within(1e-6f), at);
                    continue;
                }
                Assert.That(Length(product), Is.EqualTo(1.0).Within(1e-6), at);
                Assert.That(AngleAfterRotation(q, from, to), Is.LessThan(1e-5), at);
                Assert.That(RotationAngle(q), Is.EqualTo(Angle(from, to)).Within(1e-5), at);
                var v = new Vector3(q.X, q.Y, q.Z);
                Assert.That(Math.Abs(Dot(v, from)) / Length(from), Is.LessThan(1e-6), at);
                Assert.That(Math.Abs(Dot(v, to)) / Length(to), Is.LessThan(1e-6), at);
            }
        }

        [Test]
        public void FromToTimes_HugeVectors_StayFiniteAndUnit()
        {
            var from = new Vector3(3e14f, 0f, 0f);
            var to = new Vector3(0f, 2e14f, 0f);
            var q = Rotations.FromToTimes(from, from.Length(), to, Quaternion.Identity);
            Assert.That(Rotations.IsFinite(q), Is.True);
            Assert.That((double)q.Length(), Is.EqualTo(1.0).Within(1e-6));
            Assert.That(Rotations.Angle(Vector3.Transform(Vector3.UnitX, q), Vector3.UnitY), Is.LessThan(1e-5));
        }


        [Test]
        public void FromTo_HandWorked()
        {
            // +X onto +Y is +90° about +Z: (0, 0, sin 45°, cos 45°).
            AssertSameRotation(Rotations.FromTo(Vector3.UnitX, new Vector3(0, 3, 0)), new Quaternion(0, 0, (float)Sqrt2Over2, (float)Sqrt2Over2));
            // Same direction, different length: no rotation.
            AssertSameRotation(Rotations.FromTo(new Vector3(1, 2, 3), new Vector3(2, 4, 6)), Quaternion.Identity);
            // Opposite: a half turn (w = 0) about an axis perpendicular to +X.
            var half = Rotations.FromTo(Vector3.UnitX, -Vector3.UnitX);
            Assert.That(half.W, Is.EqualTo(0f).Within(1e-7f));
            Assert.That(half.X, Is.EqualTo(0f).Within(1e-7f));
            Assert.That(Math.Sqrt((double)half.Y * half.Y + (double)half.Z * half.Z), Is.EqualTo(1.0).Within(1e-6));
        }

        [Test]
        public void FromTo_ZeroOrBelowMinimumLength_IsIdentity()
        {
            var tiny = new Vector3(1e-7f, 0, 0); // below 1e-6 m
            Assert.That(Rotations.FromTo(Vector3.Zero, Vector3.UnitY), Is.EqualTo(Quaternion.Identity));
            Assert.That(Rotations.FromTo(Vector3.UnitY, Vector3.Zero), Is.EqualTo(Quaternion.Identity));
            Assert.That(Rotations.FromTo(Vector3.Zero, Vector3.Zero), Is.EqualTo(Quaternion.Identity));
            Assert.That(Rotations.FromTo(tiny, Vector3.UnitY), Is.EqualTo(Quaternion.Identity));
        }

        [Test]
        public void AnyPerpendicular_IsUnitAndPerpendicular_ForAnyLength()
        {
            var rng = new Random(1002);
            for (int i = 0; i < Cases; i++)
            {
                var v = i % 3 == 0 ? RandomAxis(rng) * RandomLength(rng) : i % 3 == 1 ? RandomUnit(rng) * 1e-5f : RandomVector(rng);
                var p = Rotations.AnyPerpendicular(v);
                string at = $"case {i}: {v:R} gave {p:R}";
                Assert.That(Length(p), Is.EqualTo(1.0).Within(1e-6), at);
                Assert.That(Math.Abs(Dot(p, v)) / Length(v), Is.LessThan(1e-6), at);
            }
            Assert.That(Length(Rotations.AnyPerpendicular(Vector3.Zero)), Is.EqualTo(1.0).Within(1e-6));
        }

        [Test]
        public void SwingTwist_Recomposes_TwistAboutAxis_SwingPerpendicular_Bulk()
        {
            var rng = new Random(1003);
            for (int i = 0; i < Cases; i++)
            {
                var axis = i % 4 == 0 ? RandomAxis(rng) * RandomLength(rng) : i % 4 == 1 ? RandomUnit(rng) * 1e-5f : RandomVector(rng);
                var perp = Vector3.Cross(axis, RandomUnit(rng));
                Quaternion q;
                switch (i % 6)
                {
                    case 0: q = AxisAngle(axis, (rng.NextDouble() * 2 - 1) * Math.PI); break; // pure twist
                    case 1: q = AxisAngle(perp, (rng.NextDouble() * 2 - 1) * Math.PI); break; // pure swing
                    case 2: q = AxisAngle(perp, Math.PI); break; // half turn perpendicular to the axis
                    case 3: q = -RandomRotation(rng); break;
                    case 4: q = AxisAngle(perp, Math.PI - 1e-4) * AxisAngle(axis, 0.3); break; // nearly degenerate
                    default: q = RandomRotation(rng); break;
                }
                Rotations.SwingTwist(q, axis, out var swing, out var twist);
                string at = $"case {i}: q {q:R} axis {axis:R} gave swing {swing:R} twist {twist:R}";
                Assert.That(Rotations.IsFinite(swing) && Rotations.IsFinite(twist), Is.True, at);
                Assert.That(Length(swing), Is.EqualTo(1.0).Within(1e-6), at);
                Assert.That(Length(twist), Is.EqualTo(1.0).Within(1e-6), at);
                Assert.That(AngleBetweenExact(swing * twist, q), Is.LessThan(1e-5), at);
                var n = Vector3.Normalize(axis);
                var tv = new Vector3(twist.X, twist.Y, twist.Z);
                var sv = new Vector3(swing.X, swing.Y, swing.Z);
                Assert.That(Length(Vector3.Cross(tv, n)), Is.LessThan(1e-6), at + " (twist off the axis)");
                Assert.That(Math.Abs(Dot(sv, n)), Is.LessThan(1e-6), at + " (swing not perpendicular)");
            }
        }

        [Test]
        public void SwingTwist_RecoversKnownParts_AndTwistAngle_Bulk()
        {
            var rng = new Random(1004);
            for (int i = 0; i < Cases; i++)
            {
                var axis = RandomVector(rng);
                var perp = Vector3.Cross(axis, RandomUnit(rng));
                double swingAngle = (rng.NextDouble() * 2 - 1) * 3.0; // away from the half turn, where twist is undefined
                double twistAngle = (rng.NextDouble() * 2 - 1) * (Math.PI - 1e-3);
                var expectedSwing = AxisAngle(perp, swingAngle);
                var expectedTwist = AxisAngle(axis, twistAngle);
                var q = expectedSwing * expectedTwist;
                Rotations.SwingTwist(q, axis, out var swing, out var twist);
                string at = $"case {i}: swing {swingAngle} twist {twistAngle} axis {axis:R}";
                Assert.That(AngleBetweenExact(swing, expectedSwing), Is.LessThan(2e-5), at);
                Assert.That(AngleBetweenExact(twist, expectedTwist), Is.LessThan(2e-5), at);
                Assert.That(Rotations.TwistAngle(q, axis), Is.EqualTo(twistAngle).Within(2e-5), at);
                // The other sign of q is the same rotation and must give the same angle.
                Assert.That(Rotations.TwistAngle(-q, axis), Is.EqualTo(twistAngle).Within(2e-5), at);
            }
        }

        [Test]
        public void SwingTwist_ZeroAxis_IsAllSwing_AndTwistAngleZero()
        {
            var q = AxisAngle(new Vector3(1, 2, 3), 1.0);
            Rotations.SwingTwist(q, Vector3.Zero, out var swing, out var twist);
            Assert.That(swing, Is.EqualTo(q));
            Assert.That(twist, Is.EqualTo(Quaternion.Identity));
            Assert.That(Rotations.TwistAngle(q, Vector3.Zero), Is.EqualTo(0f));
        }

        [Test]
        public void TryFromAxes_RigidPairs_RecoverTheRotation_Bulk()
        {
            var rng = new Random(1005);
            for (int i = 0; i < Cases; i++)
            {
                var restPrimary = i % 5 == 0 ? RandomAxis(rng) * RandomLength(rng) : RandomVector(rng);
                Vector3 restSecondary;
                do
                    restSecondary = i % 5 == 1 ? RandomAxis(rng) * RandomLength(rng) : RandomVector(rng);
                while (Math.Sin(Angle(restPrimary, restSecondary)) < 0.1);
                var r = i % 7 == 0 ? Quaternion.Identity : RandomRotation(rng);
                var primary = Vector3.Normalize(Rotate(r, restPrimary)) * RandomLength(rng);
                // Adding any multiple of the primary leaves the perpendicular part, hence the answer, alone.
                var secondary = Rotate(r, restSecondary);
                secondary += Vector3.Normalize(primary) * (float)((rng.NextDouble() * 2 - 1) * Length(secondary));
                string at = $"case {i}: rest ({restPrimary:R}, {restSecondary:R}) under {r:R}";
                Assert.That(Rotations.TryFromAxes(restPrimary, restSecondary, primary, secondary, out var q), Is.True, at);
                Assert.That(AngleBetweenExact(q, r), Is.LessThan(1e-5), at + $" gave {q:R}");
            }
        }

        [Test]
        public void TryFromAxes_PrimaryExact_SecondaryClosest_Bulk()
        {
            var rng = new Random(1006);
            for (int i = 0; i < Cases; i++)
            {
                RandomPair(rng, 0, out var restPrimary, out var restSecondary);
                RandomPair(rng, 0, out var primary, out var secondary);
                switch (i % 5)
                {
                    case 1: secondary = Tilt(primary * 0.5f, 1e-4 + 1e-3 * rng.NextDouble(), rng); break; // nearly collinear target
                    case 2: restSecondary = Tilt(-restPrimary, 1e-4 + 1e-3 * rng.NextDouble(), rng); break; // nearly collinear rest
                    case 3: primary = RandomAxis(rng) * 1e-5f; secondary = RandomAxis(rng) * 1e-5f; break;
                    case 4: restPrimary = RandomUnit(rng) * 1e-5f; restSecondary = RandomVector(rng); break;
                }
                if (Math.Sin(Angle(primary, secondary)) < 1e-4 || Math.Sin(Angle(restPrimary, restSecondary)) < 1e-4)
                    continue; // axis-aligned draws can be collinear; those are tested below
                string at = $"case {i}: ({restPrimary:R}, {restSecondary:R}) -> ({primary:R}, {secondary:R})";
                Assert.That(Rotations.TryFromAxes(restPrimary, restSecondary, primary, secondary, out var q), Is.True, at);
                Assert.That(Rotations.IsFinite(q), Is.True, at);
                Assert.That(Length(q), Is.EqualTo(1.0).Within(1e-6), at);
                Assert.That(AngleAfterRotation(q, restPrimary, primary), Is.LessThan(1e-5), at);
                Perpendicular(restSecondary, restPrimary, out var rx, out var ry, out var rz);
                Perpendicular(secondary, primary, out var tx, out var ty, out var tz);
                Rotate(q, rx, ry, rz, out var ix, out var iy, out var iz);
                Assert.That(ReferenceMath.Angle(ix, iy, iz, tx, ty, tz), Is.LessThan(1e-5), at);

                // Closest: turning further about the target primary, either way, only moves the image
                // of the rest secondary away from the target secondary.
                Rotate(q, restSecondary.X, restSecondary.Y, restSecondary.Z, out var sx, out var sy, out var sz);
                double best = CosineTo(sx, sy, sz, secondary);
                double sinProduct = Math.Sin(Angle(restPrimary, restSecondary)) * Math.Sin(Angle(primary, secondary));
                if (sinProduct > 0.05)
                {
                    foreach (double delta in new[] { -0.01, 0.01 })
                    {
                        Rotate(AxisAngle(primary, delta), sx, sy, sz, out var ox, out var oy, out var oz);
                        Assert.That(CosineTo(ox, oy, oz, secondary), Is.LessThan(best), at + $" (turning by {delta} got closer)");
                    }
                }
            }
        }

        [Test]
        public void TryFromAxes_DegeneratePairs_ReturnFalseAndIdentity()
        {
            var rng = new Random(1007);
            for (int i = 0; i < Cases; i++)
            {
                var good = RandomUnit(rng) * 0.5f;
                var goodSecond = Rotations.AnyPerpendicular(good) * 2f;
                var v = RandomVector(rng);
                float k = RandomLength(rng) * (rng.Next(2) == 0 ? 1 : -1);
                Vector3 a, b;
                switch (i % 5)
                {
                    case 0: a = v; b = v * k; break; // collinear by scaling
                    case 1: a = v; b = v; break;
                    case 2: a = Vector3.Zero; b = v; break;
                    case 3: a = v; b = Vector3.Zero; break;
                    default: a = RandomAxis(rng) * 1e-7f; b = RandomAxis(rng); break; // below 1e-6 m
                }
                string at = $"case {i}: ({a:R}, {b:R})";
                bool asTarget = Rotations.TryFromAxes(good, goodSecond, a, b, out var q1);
                bool asRest = Rotations.TryFromAxes(a, b, good, goodSecond, out var q2);
                Assert.That(asTarget, Is.False, at);
                Assert.That(asRest, Is.False, at);
                Assert.That(q1, Is.EqualTo(Quaternion.Identity), at);
                Assert.That(q2, Is.EqualTo(Quaternion.Identity), at);
            }
        }

        [Test]
        public void TryFromAxes_CollinearThreshold_Is1e5Radians()
        {
            var p = new Vector3(0.3f, -0.2f, 0.9f);
            var rng = new Random(1008);
            Assert.That(Rotations.TryFromAxes(Vector3.UnitZ, Vector3.UnitY, p, Tilt(p, 1e-6, rng), out _), Is.False);
            Assert.That(Rotations.TryFromAxes(Vector3.UnitZ, Vector3.UnitY, p, Tilt(p, 1e-4, rng), out _), Is.True);
        }

        [Test]
        public void LookRotation_HandWorked_MatchesUnity()
        {
            float h = (float)Sqrt2Over2;
            // Looking along +X with +Y up is a +90° yaw (Unity: Quaternion.Euler(0, 90, 0)).
            AssertSameRotation(Rotations.LookRotation(Vector3.UnitX, Vector3.UnitY), new Quaternion(0, h, 0, h));
            AssertSameRotation(Rotations.LookRotation(-Vector3.UnitX, Vector3.UnitY), new Quaternion(0, -h, 0, h));
            AssertSameRotation(Rotations.LookRotation(Vector3.UnitZ, Vector3.UnitY), Quaternion.Identity);
            AssertSameRotation(Rotations.LookRotation(-Vector3.UnitZ, Vector3.UnitY), new Quaternion(0, 1, 0, 0));
            // Looking straight up with -Z as up: Euler(-90, 0, 0), since Euler(90, 0, 0) turns forward to down.
            AssertSameRotation(Rotations.LookRotation(Vector3.UnitY, -Vector3.UnitZ), new Quaternion(-h, 0, 0, h));
            // Up only as close as it can be: forward +Z, up (1, 1, 0) rolls -45° about Z (Euler(0, 0, -45)).
            var s = (float)Math.Sin(-Math.PI / 8);
            var c = (float)Math.Cos(Math.PI / 8);
            AssertSameRotation(Rotations.LookRotation(Vector3.UnitZ, new Vector3(1, 1, 0)), new Quaternion(0, 0, s, c));
            // Unnormalised input and an up that leans towards forward do not change the answer.
            AssertSameRotation(Rotations.LookRotation(new Vector3(5, 0, 0), new Vector3(3, 2, 0)), new Quaternion(0, h, 0, h));
        }

        [Test]
        public void LookRotation_Bulk_ForwardExact_UpClosest_RightIsUpCrossForward()
        {
            var rng = new Random(1009);
            for (int i = 0; i < Cases; i++)
            {
                RandomPair(rng, i % 2 == 0 ? 0 : 6, out var forward, out var up);
                if (Math.Sin(Angle(forward, up)) < 1e-4)
                    continue;
                var q = Rotations.LookRotation(forward, up);
                string at = $"case {i}: forward {forward:R} up {up:R} gave {q:R}";
                Assert.That(AngleAfterRotation(q, Vector3.UnitZ, forward), Is.LessThan(1e-5), at);
                Perpendicular(up, forward, out var ux, out var uy, out var uz);
                Rotate(q, 0, 1, 0, out var yx, out var yy, out var yz);
                Assert.That(ReferenceMath.Angle(yx, yy, yz, ux, uy, uz), Is.LessThan(1e-5), at);
                // Unity's right vector is Vector3.Cross(up, forward) in its left-handed frame.
                Rotate(q, 1, 0, 0, out var xx, out var xy, out var xz);
                double rx = (double)up.Y * forward.Z - (double)up.Z * forward.Y;
                double ry = (double)up.Z * forward.X - (double)up.X * forward.Z;
                double rz = (double)up.X * forward.Y - (double)up.Y * forward.X;
                Assert.That(ReferenceMath.Angle(xx, xy, xz, rx, ry, rz), Is.LessThan(1e-5), at);
            }
        }

        [Test]
        public void LookRotation_Degenerate_FallsBack()
        {
            var forward = new Vector3(0.2f, 0.5f, -0.7f);
            Assert.That(AngleAfterRotation(Rotations.LookRotation(forward, forward * 3), Vector3.UnitZ, forward), Is.LessThan(1e-5));
            Assert.That(AngleAfterRotation(Rotations.LookRotation(forward, Vector3.Zero), Vector3.UnitZ, forward), Is.LessThan(1e-5));
            Assert.That(Rotations.LookRotation(Vector3.Zero, Vector3.UnitY), Is.EqualTo(Quaternion.Identity));
        }

        [Test]
        public void FromBasis_RoundTripsRotations_Bulk()
        {
            var rng = new Random(1010);
            var special = new[]
            {
                Quaternion.Identity, new Quaternion(1, 0, 0, 0), new Quaternion(0, 1, 0, 0), new Quaternion(0, 0, 1, 0),
                AxisAngle(new Vector3(1, 1, 0), Math.PI), AxisAngle(new Vector3(1, 1, 1), Math.PI), AxisAngle(new Vector3(-1, 2, 0.5f), Math.PI),
                AxisAngle(new Vector3(0, 0, 1), Math.PI - 1e-4), AxisAngle(new Vector3(1, -1, 1), Math.PI - 1e-6), AxisAngle(Vector3.UnitY, 1e-6),
            };
            for (int i = 0; i < Cases; i++)
            {
                var q = i < special.Length ? special[i] : i % 3 == 0 ? AxisAngle(RandomUnit(rng), Math.PI - 0.01 * rng.NextDouble()) : RandomRotation(rng);
                var x = Column(q, 1, 0, 0);
                var y = Column(q, 0, 1, 0);
                var z = Column(q, 0, 0, 1);
                var back = Rotations.FromBasis(x, y, z);
                string at = $"case {i}: {q:R} gave {back:R}";
                Assert.That(Length(back), Is.EqualTo(1.0).Within(1e-6), at);
                Assert.That(AngleBetweenExact(back, q), Is.LessThan(1e-6), at);
            }
        }

        [Test]
        public void MakeContinuous_NoNegativeNeighbours_SameRotations_Bulk()
        {
            var rng = new Random(1011);
            int total = 0;
            while (total < Cases)
            {
                int n = rng.Next(1, 40);
                var sequence = new Quaternion[n];
                var step = AxisAngle(RandomUnit(rng), rng.NextDouble() * 0.5);
                sequence[0] = RandomRotation(rng);
                for (int i = 1; i < n; i++)
                    sequence[i] = rng.Next(5) == 0 ? RandomRotation(rng) : sequence[i - 1] * step;
                for (int i = 0; i < n; i++)
                    if (rng.Next(2) == 0)
                        sequence[i] = -sequence[i];
                var original = (Quaternion[])sequence.Clone();
                Rotations.MakeContinuous(sequence);
                for (int i = 0; i < n; i++)
                {
                    Assert.That(sequence[i] == original[i] || sequence[i] == -original[i], Is.True, $"element {i} changed rotation");
                    if (i > 0)
                        Assert.That(Quaternion.Dot(sequence[i - 1], sequence[i]), Is.GreaterThanOrEqualTo(0f), $"neighbours {i - 1}, {i}");
                }
                Assert.That(sequence[0], Is.EqualTo(original[0]), "the first element anchors the sequence");
                total += n;
            }
        }

        [Test]
        public void AngleOfVectors_MatchesDoubleReference_Near0AndPi_Bulk()
        {
            var rng = new Random(1012);
            for (int i = 0; i < Cases; i++)
            {
                var a = RandomVector(rng);
                double tilt = Math.Pow(10, -7 + 5 * rng.NextDouble()); // 1e-7 .. 1e-2 rad
                Vector3 b;
                switch (i % 4)
                {
                    case 0: b = Tilt(a * 2.5f, tilt, rng); break; // near 0
                    case 1: b = Tilt(-a * 0.3f, tilt, rng); break; // near π
                    case 2: b = RandomAxis(rng) * RandomLength(rng); a = RandomAxis(rng) * RandomLength(rng); break;
                    default: b = RandomVector(rng); break;
                }
                double expected = ReferenceMath.Angle(a, b);
                float actual = Rotations.Angle(a, b);
                Assert.That(actual, Is.EqualTo(expected).Within(1e-6 * expected + 1e-12), $"case {i}: {a:R}, {b:R}");
            }
            Assert.That(Rotations.Angle(Vector3.Zero, Vector3.UnitX), Is.EqualTo(0f));
            Assert.That(Rotations.Angle(Vector3.UnitX, -Vector3.UnitX), Is.EqualTo((float)Math.PI));
        }

        [Test]
        public void AngleOfQuaternions_AccurateForSmallAngles_Bulk()
        {
            var rng = new Random(1013);
            for (int i = 0; i < Cases; i++)
            {
                var a = RandomRotation(rng);
                double angle = i % 2 == 0 ? Math.Pow(10, -6 + 6 * rng.NextDouble()) : rng.NextDouble() * Math.PI;
                var b = a * AxisAngle(RandomUnit(rng), angle);
                if (rng.Next(2) == 0)
                    b = -b;
                double expected = AngleBetweenExact(a, b);
                Assert.That(Rotations.Angle(a, b), Is.EqualTo(expected).Within(1e-6 * expected + 1e-12), $"case {i}: {a:R}, {b:R}");
            }
            Assert.That(Rotations.Angle(Quaternion.Identity, new Quaternion(0, 1, 0, 0)), Is.EqualTo((float)Math.PI).Within(1e-6f));
        }

        [Test]
        public void NoNaN_ForAnyFiniteInput_Bulk()
        {
            var rng = new Random(1014);
            for (int i = 0; i < Cases; i++)
            {
                var a = Extreme(rng);
                var b = Extreme(rng);
                var c = Extreme(rng);
                var d = Extreme(rng);
                // Quaternions are kept below 1e20 per component: beyond that a product overflows float
                // whatever the algorithm does.
                var q = i % 2 == 0 ? RandomRotation(rng) : new Quaternion(Vector3.Clamp(a, new Vector3(-1e20f), new Vector3(1e20f)), (float)rng.NextDouble() - 0.5f);
                string at = $"case {i}: {a:R} {b:R} {c:R} {d:R} {q:R}";
                Assert.That(Rotations.IsFinite(Rotations.FromTo(a, b)), Is.True, at + " FromTo");
                Assert.That(Rotations.IsFinite(Rotations.AnyPerpendicular(a)), Is.True, at + " AnyPerpendicular");
                Rotations.TryFromAxes(a, b, c, d, out var fromAxes);
                Assert.That(Rotations.IsFinite(fromAxes), Is.True, at + " TryFromAxes");
                Assert.That(Rotations.IsFinite(Rotations.LookRotation(a, b)), Is.True, at + " LookRotation");
                Assert.That(Rotations.IsFinite(Rotations.FromBasis(a, b, c)), Is.True, at + " FromBasis");
                Assert.That(float.IsFinite(Rotations.Angle(a, b)), Is.True, at + " Angle(v)");
                Assert.That(float.IsFinite(Rotations.Angle(q, fromAxes)), Is.True, at + " Angle(q)");
                Rotations.SwingTwist(q, b, out var swing, out var twist);
                Assert.That(Rotations.IsFinite(swing) && Rotations.IsFinite(twist), Is.True, at + " SwingTwist");
                Assert.That(float.IsFinite(Rotations.TwistAngle(q, b)), Is.True, at + " TwistAngle");
            }
        }

        private static readonly float[] s_extremes =
        {
            0f, -0f, 1e-30f, -1e-30f, 1e-20f, 1e-7f, -1e-6f, 1e-5f, -1e-5f, 1f, -1f, 0.5f, 1e20f, -1e20f,
            3e38f, -3e38f, float.MaxValue, float.Epsilon, -float.Epsilon,
        };

        private static Vector3 Extreme(Random rng)
        {
            float Pick() => rng.Next(3) == 0 ? (float)(rng.NextDouble() * 2 - 1) : s_extremes[rng.Next(s_extremes.Length)];
            return new Vector3(Pick(), Pick(), Pick());
        }

        private static Vector3 Column(Quaternion q, double x, double y, double z)
        {
            Rotate(q, x, y, z, out var cx, out var cy, out var cz);
            return new Vector3((float)cx, (float)cy, (float)cz);
        }

        /// <summary>The part of v perpendicular to <paramref name="axis"/>, in double.</summary>
        private static void Perpendicular(Vector3 v, Vector3 axis, out double x, out double y, out double z)
        {
            double t = Dot(v, axis) / Dot(axis, axis);
            x = v.X - t * axis.X;
            y = v.Y - t * axis.Y;
            z = v.Z - t * axis.Z;
        }

        private static double CosineTo(double x, double y, double z, Vector3 target) =>
            (x * target.X + y * target.Y + z * target.Z) / (Math.Sqrt(x * x + y * y + z * z) * Length(target));

        private static void AssertSameRotation(Quaternion actual, Quaternion expected)
        {
            Assert.That(AngleBetweenExact(actual, expected), Is.LessThan(1e-6), $"{actual:R} is not {expected:R}");
            Assert.That(Length(actual), Is.EqualTo(1.0).Within(1e-6));
        }
    }
}
