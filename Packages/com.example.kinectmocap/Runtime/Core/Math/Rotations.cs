// Rotation math on System.Numerics with the degenerate cases handled explicitly: zero-length,
// parallel and antiparallel input, collinear axis pairs. Same conventions as Unity's Quaternion
// (a * b applies b first; components match Unity's for the same rotation).
using System;
using System.Numerics;

namespace KinectMocap
{
    public static class Rotations
    {
        /// <summary>Squared length below which a direction is treated as zero (1e-6 m).</summary>
        public const float MinLengthSquared = 1e-12f;

        /// <summary>sin² of the angle below which an axis pair counts as collinear (1e-5 rad): float
        /// input that is collinear by construction (v and 0.1f * v) differs by ~1e-7 rad after rounding.</summary>
        private const double CollinearSinSquared = 1e-10;

        // Internals run in double: float inputs are exact there, squared lengths of any finite float
        // cannot overflow, and cross products of nearly (anti)parallel directions keep their digits.

        /// <summary>The shortest rotation taking the direction of <paramref name="from"/> onto that of
        /// <paramref name="to"/>: its axis is perpendicular to both. Identity when either is zero-length;
        /// for opposite directions, a half turn about an axis perpendicular to <paramref name="from"/>.</summary>
        public static Quaternion FromTo(Vector3 from, Vector3 to)
        {
            // The common, well-conditioned case in float (a third of the double path's cost): the
            // half-way quaternion (f x t, |f||t| + f.t) loses no digits while f.t > -0.9 |f||t|.
            float lf32 = from.LengthSquared(), lt32 = to.LengthSquared();
            if (lf32 > 1e-6f && lt32 > 1e-6f && lf32 < 1e30f && lt32 < 1e30f)
            {
                float lft32 = MathF.Sqrt(lf32 * lt32);
                float fdt32 = Vector3.Dot(from, to);
                if (fdt32 > -0.9f * lft32)
                    return Quaternion.Normalize(new Quaternion(Vector3.Cross(from, to), lft32 + fdt32));
            }
            return FromToPrecise(from, to);
        }

        /// <summary>FromTo(from, to) * right for a <paramref name="from"/> whose length is known (a rest vector
        /// turned by unit rotations): |f x t, |f||t| + f.t|² = 2 |f||t| (|f||t| + f.t), so the normalisation needs
        /// no four-component dot product and |f| no square root, and it is applied after the product (a
        /// product is linear in each factor), so the product need not wait for the square root and division,
        /// which run beside it: the chain through a bone is shorter. The cases FromTo sends to its double
        /// path go there too, and so do lengths whose product would overflow the normalisation.</summary>
        [System.Runtime.CompilerServices.MethodImpl(System.Runtime.CompilerServices.MethodImplOptions.AggressiveInlining)]
        internal static Quaternion FromToTimes(Vector3 from, float fromLength, Vector3 to, Quaternion right)
        {
            float lt = Dot(to, to);
            if (fromLength > 1e-3f && fromLength < 1e15f && lt > 1e-6f && lt < 1e30f)
            {
                float l = fromLength * MathF.Sqrt(lt);
                float d = Dot(from, to);
                // 2 l (l + d) stays finite below l = 1e18.
                if (d > -0.9f * l && l < 1e18f)
                {
                    float w = l + d;
                    float inv = 1f / MathF.Sqrt(2f * l * w);
                    return new Quaternion(Vector3.Cross(from, to), w) * right * inv;
                }
            }
            return FromToPrecise(from, to) * right;
        }

        /// <summary>FromTo in double, for tiny, huge and nearly opposite directions; kept out of line so
        /// the float path stays small enough to inline.</summary>
        [System.Runtime.CompilerServices.MethodImpl(System.Runtime.CompilerServices.MethodImplOptions.NoInlining)]
        private static Quaternion FromToPrecise(Vector3 from, Vector3 to)
        {
            double fx = from.X, fy = from.Y, fz = from.Z, tx = to.X, ty = to.Y, tz = to.Z;
            double lf = fx * fx + fy * fy + fz * fz, lt = tx * tx + ty * ty + tz * tz;
            if (!(lf > MinLengthSquared) || double.IsInfinity(lf) || !(lt > MinLengthSquared) || double.IsInfinity(lt))
                return Quaternion.Identity;
            // Half-way quaternion (f x t, |f||t| + f.t), normalised once: the same as with unit
            // vectors scaled by |f||t| > 0, exact and free of trigonometry while 1 + a.b keeps its digits.
            double lft = Math.Sqrt(lf * lt);
            double fdt = fx * tx + fy * ty + fz * tz;
            if (fdt > -0.9 * lft)
                return ToUnitQuaternion(fy * tz - fz * ty, fz * tx - fx * tz, fx * ty - fy * tx, lft + fdt);
            TryUnit(from, out var ax, out var ay, out var az);
            TryUnit(to, out var bx, out var by, out var bz);
            double d = ax * bx + ay * by + az * bz;
            double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
            double s = Math.Sqrt(cx * cx + cy * cy + cz * cz);
            if (s < 1e-12)
            {
                // Antiparallel to within 1e-12 rad: the pair defines no axis.
                Perpendicular(ax, ay, az, out cx, out cy, out cz);
            }
            else
            {
                // a x b is perpendicular to a only up to rounding, and near antiparallel a tilted axis
                // moves the image of a by twice the tilt; remove the tilt, then normalise.
                double t = cx * ax + cy * ay + cz * az;
                cx -= t * ax;
                cy -= t * ay;
                cz -= t * az;
                double inv = 1.0 / Math.Sqrt(cx * cx + cy * cy + cz * cz);
                cx *= inv;
                cy *= inv;
                cz *= inv;
            }
            double half = 0.5 * Math.Atan2(s, d);
            double sh = Math.Sin(half);
            return ToUnitQuaternion(cx * sh, cy * sh, cz * sh, Math.Cos(half));
        }

        /// <summary>Vector3.Dot as a product and two scalar adds: the dpps instruction Vector3.Dot
        /// becomes is several times slower on some x64 cores (8 micro-ops, ~15 cycles on Zen 1), and
        /// the solver's chains are made of dot products. Equal to Vector3.Dot to float rounding.</summary>
        [System.Runtime.CompilerServices.MethodImpl(System.Runtime.CompilerServices.MethodImplOptions.AggressiveInlining)]
        internal static float Dot(Vector3 a, Vector3 b)
        {
            var m = a * b;
            return m.X + m.Y + m.Z;
        }

        /// <summary>Vector3.Transform(v, q) for a unit q in two cross products instead of two quaternion
        /// products (v + 2w (q.xyz x v) + 2 q.xyz x (q.xyz x v)), for the solver's per-bone work.</summary>
        [System.Runtime.CompilerServices.MethodImpl(System.Runtime.CompilerServices.MethodImplOptions.AggressiveInlining)]
        internal static Vector3 Rotate(Vector3 v, Quaternion q)
        {
            var u = new Vector3(q.X, q.Y, q.Z);
            var t = Vector3.Cross(u, v);
            t += t;
            return v + t * q.W + Vector3.Cross(u, t);
        }

        /// <summary>A unit vector perpendicular to <paramref name="v"/> (any length); +X for a zero vector.</summary>
        public static Vector3 AnyPerpendicular(Vector3 v)
        {
            if (!TryUnit(v, out var x, out var y, out var z))
                return Vector3.UnitX;
            Perpendicular(x, y, z, out var px, out var py, out var pz);
            return new Vector3((float)px, (float)py, (float)pz);
        }

        /// <summary>Splits <paramref name="q"/> into a twist about <paramref name="axis"/> and the swing
        /// that follows it: q = swing * twist, the swing's axis perpendicular to <paramref name="axis"/>.
        /// A rotation with no component about the axis (a half turn perpendicular to it) has identity
        /// twist; so does any rotation for a zero axis.</summary>
        public static void SwingTwist(Quaternion q, Vector3 axis, out Quaternion swing, out Quaternion twist)
        {
            if (!TryUnit(axis, out var nx, out var ny, out var nz))
            {
                swing = q;
                twist = Quaternion.Identity;
                return;
            }
            double p = q.X * nx + q.Y * ny + q.Z * nz;
            double w = q.W;
            double len = Math.Sqrt(p * p + w * w);
            double qLen = Math.Sqrt((double)q.X * q.X + (double)q.Y * q.Y + (double)q.Z * q.Z + w * w);
            if (!(len > 1e-9 * qLen))
            {
                swing = q;
                twist = Quaternion.Identity;
                return;
            }
            twist = ToUnitQuaternion(nx * p, ny * p, nz * p, w);
            swing = q * Quaternion.Conjugate(twist);
        }

        /// <summary>The signed angle (radians, -π..π) of a rotation about <paramref name="axis"/>: the
        /// twist part of q; 0 for a zero axis.</summary>
        public static float TwistAngle(Quaternion q, Vector3 axis)
        {
            if (!TryUnit(axis, out var nx, out var ny, out var nz))
                return 0f;
            double s = q.X * nx + q.Y * ny + q.Z * nz;
            double w = q.W;
            // q and -q are the same rotation; taking w >= 0 keeps the angle in -π..π.
            if (w < 0)
            {
                s = -s;
                w = -w;
            }
            return (float)(2.0 * Math.Atan2(s, w));
        }

        /// <summary>The rotation that takes the rest pair (primary, secondary) onto the target pair:
        /// the primary lands exactly on the target primary, and the secondary's part perpendicular to
        /// the primary onto the target secondary's part perpendicular to the target primary (the
        /// closest it can get). False when a pair is degenerate: a vector shorter than 1e-6 m, or the
        /// two within 1e-5 rad of collinear.</summary>
        public static bool TryFromAxes(Vector3 restPrimary, Vector3 restSecondary, Vector3 primary, Vector3 secondary, out Quaternion rotation)
        {
            if (TryFrame(restPrimary, restSecondary, out var r) && TryFrame(primary, secondary, out var t))
            {
                // R = T * Rest^T, where each frame's columns are (primary, secondary, primary x secondary).
                rotation = FromMatrix(
                    t.Ax * r.Ax + t.Sx * r.Sx + t.Cx * r.Cx, t.Ax * r.Ay + t.Sx * r.Sy + t.Cx * r.Cy, t.Ax * r.Az + t.Sx * r.Sz + t.Cx * r.Cz,
                    t.Ay * r.Ax + t.Sy * r.Sx + t.Cy * r.Cx, t.Ay * r.Ay + t.Sy * r.Sy + t.Cy * r.Cy, t.Ay * r.Az + t.Sy * r.Sz + t.Cy * r.Cz,
                    t.Az * r.Ax + t.Sz * r.Sx + t.Cz * r.Cx, t.Az * r.Ay + t.Sz * r.Sy + t.Cz * r.Cy, t.Az * r.Az + t.Sz * r.Sz + t.Cz * r.Cz);
                return true;
            }
            rotation = Quaternion.Identity;
            return false;
        }

        /// <summary>The rotation taking +X onto <paramref name="primary"/> and +Y onto the secondary's
        /// part perpendicular to it: TryFromAxes(UnitX, UnitY, primary, secondary) without the rest
        /// pair's work, for rest pairs that are fixed and can be inverted once
        /// (TryFromAxes(r1, r2, t1, t2) = TryFromFrame(t1, t2) * conj(TryFromFrame(r1, r2))).</summary>
        [System.Runtime.CompilerServices.MethodImpl(System.Runtime.CompilerServices.MethodImplOptions.AggressiveInlining)]
        public static bool TryFromFrame(Vector3 primary, Vector3 secondary, out Quaternion rotation)
        {
            // Float for the common case: both at least 1 mm long and more than 1 mrad apart, where
            // float keeps ~1e-6 rad; the rest goes to the double path with its finer thresholds.
            float lp = Dot(primary, primary), lb = Dot(secondary, secondary);
            if (lp > 1e-6f && lb > 1e-6f && lp < 1e30f && lb < 1e30f)
            {
                // The secondary's part perpendicular to the raw primary needs no square root, so the
                // two axes' normalisations do not wait on each other.
                var sp = secondary - primary * (Dot(primary, secondary) / lp);
                float ls = Dot(sp, sp);
                if (ls > 1e-6f * lb)
                {
                    var a = primary * (1f / MathF.Sqrt(lp));
                    var sv = sp * (1f / MathF.Sqrt(ls));
                    var c = Vector3.Cross(a, sv);
                    rotation = FromMatrixFloat(a.X, sv.X, c.X, a.Y, sv.Y, c.Y, a.Z, sv.Z, c.Z, out float scale) * scale;
                    return true;
                }
            }
            return TryFromFramePrecise(primary, secondary, out rotation);
        }

        /// <summary>TryFromFrame(primary, secondary) * right, the frame's normalisation applied after the
        /// product so the product runs beside its square root and division; identity * right on failure.</summary>
        [System.Runtime.CompilerServices.MethodImpl(System.Runtime.CompilerServices.MethodImplOptions.AggressiveInlining)]
        internal static bool TryFromFrameTimes(Vector3 primary, Vector3 secondary, Quaternion right, out Quaternion rotation)
        {
            // As TryFromFrame, with the chain from the inputs to the matrix shortened: the secondary's
            // perpendicular part scaled by |primary|² (no division), and the third axis crossed from the
            // raw pair and scaled after, beside the normalisations. lp, lb < 1e12 keep lp² lb finite.
            float lp = Dot(primary, primary), lb = Dot(secondary, secondary);
            if (lp > 1e-6f && lb > 1e-6f && lp < 1e12f && lb < 1e12f)
            {
                var sp = secondary * lp - primary * Dot(primary, secondary);
                float ls = Dot(sp, sp);
                if (ls > 1e-6f * lb * (lp * lp))
                {
                    float ia = 1f / MathF.Sqrt(lp), isp = 1f / MathF.Sqrt(ls);
                    var a = primary * ia;
                    var sv = sp * isp;
                    var c = Vector3.Cross(primary, sp) * (ia * isp);
                    var q = FromMatrixFloat(a.X, sv.X, c.X, a.Y, sv.Y, c.Y, a.Z, sv.Z, c.Z, out float scale);
                    rotation = q * right * scale;
                    return true;
                }
            }
            bool ok = TryFromFramePrecise(primary, secondary, out rotation);
            rotation *= right;
            return ok;
        }

        /// <summary>Shepperd's quaternion of an orthonormal matrix, unnormalised, and the scale that makes it unit.</summary>
        [System.Runtime.CompilerServices.MethodImpl(System.Runtime.CompilerServices.MethodImplOptions.AggressiveInlining)]
        private static Quaternion FromMatrixFloat(float m00, float m01, float m02, float m10, float m11, float m12, float m20, float m21, float m22, out float scale)
        {
            // Shepperd's method, each branch scaled by 4|largest component| as in FromMatrix. The
            // matrix is orthonormal to float rounding, so that component is sqrt(k)/2 for the branch's
            // k = 1 + (signed diagonal sum) and the scale 2 sqrt(k) is known before the products: no
            // four-component normalisation on the way out.
            float trace = m00 + m11 + m22;
            float k;
            Quaternion q;
            if (trace > 0f)
            {
                k = trace + 1f;
                q = new Quaternion(m21 - m12, m02 - m20, m10 - m01, k);
            }
            else if (m00 > m11 && m00 > m22)
            {
                k = 1f + m00 - m11 - m22;
                q = new Quaternion(k, m01 + m10, m02 + m20, m21 - m12);
            }
            else if (m11 > m22)
            {
                k = 1f + m11 - m00 - m22;
                q = new Quaternion(m01 + m10, k, m12 + m21, m02 - m20);
            }
            else
            {
                k = 1f + m22 - m00 - m11;
                q = new Quaternion(m02 + m20, m12 + m21, k, m10 - m01);
            }
            scale = 0.5f / MathF.Sqrt(k);
            return q;
        }

        [System.Runtime.CompilerServices.MethodImpl(System.Runtime.CompilerServices.MethodImplOptions.NoInlining)]
        private static bool TryFromFramePrecise(Vector3 primary, Vector3 secondary, out Quaternion rotation)
        {
            if (TryFrame(primary, secondary, out var t))
            {
                rotation = FromMatrix(t.Ax, t.Sx, t.Cx, t.Ay, t.Sy, t.Cy, t.Az, t.Sz, t.Cz);
                return true;
            }
            rotation = Quaternion.Identity;
            return false;
        }

        /// <summary>Unity's Quaternion.LookRotation: +Z onto forward, +Y as close to up as it can be.
        /// Falls back to the shortest rotation when up is parallel to forward, and to identity for a zero forward.</summary>
        public static Quaternion LookRotation(Vector3 forward, Vector3 up)
        {
            if (TryFromAxes(Vector3.UnitZ, Vector3.UnitY, forward, up, out var q))
                return q;
            return FromTo(Vector3.UnitZ, forward);
        }

        /// <summary>The rotation whose columns are the given orthonormal axes (the images of +X, +Y, +Z).</summary>
        public static Quaternion FromBasis(Vector3 x, Vector3 y, Vector3 z) =>
            FromMatrix(x.X, y.X, z.X, x.Y, y.Y, z.Y, x.Z, y.Z, z.Z);

        /// <summary>q or -q, whichever lies in the same hemisphere as <paramref name="reference"/>.</summary>
        public static Quaternion SameHemisphere(Quaternion q, Quaternion reference) =>
            Quaternion.Dot(q, reference) < 0f ? -q : q;

        /// <summary>Flips signs along a sequence so that neighbours lie in the same hemisphere
        /// (the sign of a quaternion does not change the rotation, but interpolated curves do).</summary>
        public static void MakeContinuous(Span<Quaternion> sequence)
        {
            for (int i = 1; i < sequence.Length; i++)
                sequence[i] = SameHemisphere(sequence[i], sequence[i - 1]);
        }

        /// <summary>The angle in radians of the rotation taking a to b (0..π), accurate near 0 (an
        /// acos of the dot product loses half the digits there); inputs need not be unit length.</summary>
        public static float Angle(Quaternion a, Quaternion b)
        {
            // conj(a) * b = (aw*bv - bw*av - av x bv, aw*bw + av.bv).
            double ax = a.X, ay = a.Y, az = a.Z, aw = a.W, bx = b.X, by = b.Y, bz = b.Z, bw = b.W;
            double vx = aw * bx - bw * ax - (ay * bz - az * by);
            double vy = aw * by - bw * ay - (az * bx - ax * bz);
            double vz = aw * bz - bw * az - (ax * by - ay * bx);
            double w = aw * bw + ax * bx + ay * by + az * bz;
            return (float)(2.0 * Math.Atan2(Math.Sqrt(vx * vx + vy * vy + vz * vz), Math.Abs(w)));
        }

        /// <summary>The angle in radians between two directions (0..π), accurate near 0 and π; 0 when either is zero.</summary>
        public static float Angle(Vector3 a, Vector3 b)
        {
            double ax = a.X, ay = a.Y, az = a.Z, bx = b.X, by = b.Y, bz = b.Z;
            double la = ax * ax + ay * ay + az * az, lb = bx * bx + by * by + bz * bz;
            if (!(la > MinLengthSquared) || double.IsInfinity(la) || !(lb > MinLengthSquared) || double.IsInfinity(lb))
                return 0f;
            // atan2 takes the unnormalised pair: both arguments carry the same factor |a||b|.
            double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
            return (float)Math.Atan2(Math.Sqrt(cx * cx + cy * cy + cz * cz), ax * bx + ay * by + az * bz);
        }

        // x * 0 is NaN for an infinite or NaN x and ±0 otherwise: one vector compare instead of three branches (where the JIT treats Vector3 as SIMD, as RyuJIT does).
        public static bool IsFinite(Vector3 v) => v * 0f == Vector3.Zero;

        public static bool IsFinite(Quaternion q) =>
            float.IsFinite(q.X) && float.IsFinite(q.Y) && float.IsFinite(q.Z) && float.IsFinite(q.W);

        /// <summary>The direction of v in double; false for a vector shorter than 1e-6 m or a non-finite one.</summary>
        private static bool TryUnit(Vector3 v, out double x, out double y, out double z)
        {
            x = v.X;
            y = v.Y;
            z = v.Z;
            double l2 = x * x + y * y + z * z;
            if (!(l2 > MinLengthSquared) || double.IsInfinity(l2))
            {
                x = y = z = 0;
                return false;
            }
            double inv = 1.0 / Math.Sqrt(l2);
            x *= inv;
            y *= inv;
            z *= inv;
            return true;
        }

        /// <summary>A unit vector perpendicular to the unit vector (x, y, z).</summary>
        private static void Perpendicular(double x, double y, double z, out double px, out double py, out double pz)
        {
            // Crossing with the axis of the smallest component keeps |v x e| >= sqrt(2/3).
            double ex = Math.Abs(x), ey = Math.Abs(y), ez = Math.Abs(z);
            if (ex <= ey && ex <= ez)
            {
                px = 0; py = z; pz = -y; // v x +X
            }
            else if (ey <= ez)
            {
                px = -z; py = 0; pz = x; // v x +Y
            }
            else
            {
                px = y; py = -x; pz = 0; // v x +Z
            }
            double inv = 1.0 / Math.Sqrt(px * px + py * py + pz * pz);
            px *= inv;
            py *= inv;
            pz *= inv;
        }

        private static Quaternion ToUnitQuaternion(double x, double y, double z, double w)
        {
            double inv = 1.0 / Math.Sqrt(x * x + y * y + z * z + w * w);
            return new Quaternion((float)(x * inv), (float)(y * inv), (float)(z * inv), (float)(w * inv));
        }

        /// <summary>Shepperd's method on a rotation matrix (m[row][column]); the result is unit length.</summary>
        private static Quaternion FromMatrix(double m00, double m01, double m02, double m10, double m11, double m12, double m20, double m21, double m22)
        {
            // Shepperd's method with each branch scaled by its positive 4|largest component|: the same
            // quaternion unnormalised, so neither that component's square root nor the three divisions
            // are needed before the one normalisation.
            double trace = m00 + m11 + m22;
            double x, y, z, w;
            if (trace > 0)
            {
                w = trace + 1;
                x = m21 - m12;
                y = m02 - m20;
                z = m10 - m01;
            }
            else if (m00 > m11 && m00 > m22)
            {
                x = 1 + m00 - m11 - m22;
                y = m01 + m10;
                z = m02 + m20;
                w = m21 - m12;
            }
            else if (m11 > m22)
            {
                x = m01 + m10;
                y = 1 + m11 - m00 - m22;
                z = m12 + m21;
                w = m02 - m20;
            }
            else
            {
                x = m02 + m20;
                y = m12 + m21;
                z = 1 + m22 - m00 - m11;
                w = m10 - m01;
            }
            return ToUnitQuaternion(x, y, z, w);
        }

        /// <summary>An orthonormal frame in double: A along the primary, S the secondary's part
        /// perpendicular to it, C = A x S (a proper rotation's columns).</summary>
        private static bool TryFrame(Vector3 primary, Vector3 secondary, out Frame frame)
        {
            frame = default;
            if (!TryUnit(primary, out var ax, out var ay, out var az))
                return false;
            double bx = secondary.X, by = secondary.Y, bz = secondary.Z;
            double lb = bx * bx + by * by + bz * bz;
            if (!(lb > MinLengthSquared) || double.IsInfinity(lb))
                return false;
            // Project the raw secondary; its length only scales the test, so it is never normalised.
            double d = ax * bx + ay * by + az * bz;
            double sx = bx - d * ax, sy = by - d * ay, sz = bz - d * az;
            double ls = sx * sx + sy * sy + sz * sz; // |b|² sin² of the angle between the pair
            if (!(ls > CollinearSinSquared * lb))
                return false;
            double inv = 1.0 / Math.Sqrt(ls);
            sx *= inv;
            sy *= inv;
            sz *= inv;
            frame = new Frame(ax, ay, az, sx, sy, sz, ay * sz - az * sy, az * sx - ax * sz, ax * sy - ay * sx);
            return true;
        }

        private readonly struct Frame
        {
            public readonly double Ax, Ay, Az, Sx, Sy, Sz, Cx, Cy, Cz;

            public Frame(double ax, double ay, double az, double sx, double sy, double sz, double cx, double cy, double cz)
            {
                Ax = ax; Ay = ay; Az = az;
                Sx = sx; Sy = sy; Sz = sz;
                Cx = cx; Cy = cy; Cz = cz;
            }
        }
    }
}
