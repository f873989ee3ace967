/* vqf.cpp - see vqf.h */
#include "vqf.h"

const VqfSettings vqfDefaultSettings = {250.0f, 3.0f,  true, true, 0.5f, 100.0f, 2.0f,
                                        0.5f,   1e-4f, 0.03f, 1.5f, 0.5f, 2.0f,  0.5f};

#define VQF_G 9.80665f
#define VQF_SQRT2 1.41421356237f

namespace {

/* Butterworth (Q = 1/sqrt(2)) by the bilinear transform with prewarping, as a state-variable filter:
 * g = tan(pi f_c T), k = 1/Q; a1 = 1 / (1 + g (g + k)), a2 = g a1, a3 = g a2. */
VqfLowPassCoeffs lowPassCoeffs(float tau, float ts) {
    const float fc = VQF_SQRT2 / (2.0f * IMU_PI * tau);
    float g = (float)tanf(IMU_PI * fc * ts);
    if (!(g > 0.0f) || !imuIsFinite(g)) g = 1e-6f;
    VqfLowPassCoeffs c;
    c.a1 = 1.0f / (1.0f + g * (g + VQF_SQRT2));
    c.a2 = g * c.a1;
    c.a3 = g * c.a2;
    return c;
}

void lowPassReset(VqfLowPass *f, float x) {
    f->s1 = 0.0f;
    f->s2 = x; /* the steady state for a constant input x */
}

float lowPassStep(VqfLowPass *f, const VqfLowPassCoeffs *c, float x) {
    const float v3 = x - f->s2;
    const float v1 = c->a1 * f->s1 + c->a2 * v3;
    const float v2 = f->s2 + c->a2 * f->s1 + c->a3 * v3;
    f->s1 = 2.0f * v1 - f->s1;
    f->s2 = 2.0f * v2 - f->s2;
    return v2;
}

/* Rows x and y of the rotation matrix of q (body -> world). */
void rotationRows(ImuQuaternion q, float r[6]) {
    r[0] = 1.0f - 2.0f * (q.y * q.y + q.z * q.z);
    r[1] = 2.0f * (q.x * q.y - q.w * q.z);
    r[2] = 2.0f * (q.x * q.z + q.w * q.y);
    r[3] = 2.0f * (q.x * q.y + q.w * q.z);
    r[4] = 1.0f - 2.0f * (q.x * q.x + q.z * q.z);
    r[5] = 2.0f * (q.y * q.z - q.w * q.x);
}

/* q v q^-1 as v + 2 w (u x v) + 2 u x (u x v), u the vector part: 18 multiplications instead of 32. */
ImuVector rotate(ImuQuaternion q, ImuVector v) {
    const float tx = 2.0f * (q.y * v.z - q.z * v.y), ty = 2.0f * (q.z * v.x - q.x * v.z), tz = 2.0f * (q.x * v.y - q.y * v.x);
    ImuVector o;
    o.x = v.x + q.w * tx + (q.y * tz - q.z * ty);
    o.y = v.y + q.w * ty + (q.z * tx - q.x * tz);
    o.z = v.z + q.w * tz + (q.x * ty - q.y * tx);
    return o;
}

/* The smallest rotation taking the unit vector v onto +Z (a 180 deg turn about X when v points down). */
ImuQuaternion alignToZ(ImuVector v) {
    ImuQuaternion c;
    const float s = 1.0f + v.z;
    if (s < 1e-6f) {
        c.w = 0.0f;
        c.x = 1.0f;
        c.y = 0.0f;
        c.z = 0.0f;
        return c;
    }
    c.w = (float)sqrtf(0.5f * s);
    const float k = 0.5f / c.w;
    c.x = v.y * k;
    c.y = -v.x * k;
    c.z = 0.0f;
    return imuQuaternionNormalise(c);
}

/* One scalar Kalman measurement z = h . b + noise (variance w) of the bias; the innovation limited to +-lim (lim <= 0: not
 * limited). Measurements with independent noise taken one after the other give the same result as taken together, at a
 * third of the cost (no matrix inverse). */
void biasScalarUpdate(Vqf *f, const float h[3], float z, float w, float lim) {
    float ph[3];
    for (int i = 0; i < 3; ++i) ph[i] = f->p[i][0] * h[0] + f->p[i][1] * h[1] + f->p[i][2] * h[2];
    const float sv = h[0] * ph[0] + h[1] * ph[1] + h[2] * ph[2] + w;
    if (!(sv > 0.0f) || !imuIsFinite(sv)) return;
    float nu = z - (h[0] * f->bias.x + h[1] * f->bias.y + h[2] * f->bias.z);
    if (lim > 0.0f) nu = imuClamp(nu, -lim, lim);
    const float inv = 1.0f / sv;
    const float k[3] = {ph[0] * inv, ph[1] * inv, ph[2] * inv};
    f->bias.x += k[0] * nu;
    f->bias.y += k[1] * nu;
    f->bias.z += k[2] * nu;
    for (int i = 0; i < 3; ++i)
        for (int j = i; j < 3; ++j) f->p[i][j] = f->p[j][i] = f->p[i][j] - k[i] * ph[j];
}

float clip(float x, float lim) { return imuClamp(x, -lim, lim); }

}  // namespace

void vqfInit(Vqf *f, const VqfSettings *s) {
    f->settings = *s;
    const float rate = s->sampleRateHz > 0.0f ? s->sampleRateHz : 250.0f;
    f->ts = 1.0f / rate;
    f->accCoeffs = lowPassCoeffs(s->tauAcc > 0.0f ? s->tauAcc : 3.0f, f->ts);
    f->restCoeffs = lowPassCoeffs(s->restFilterTau > 0.0f ? s->restFilterTau : 0.5f, f->ts);
    const float forget = s->biasForgettingTime > 0.0f ? s->biasForgettingTime : 100.0f;
    f->biasV = 0.01f * f->ts / forget; /* (0.1 deg/s)^2 per forgetting time */
    f->biasMotionW = s->biasSigmaMotion * s->biasSigmaMotion;
    f->biasVerticalW = f->biasMotionW / (s->biasVerticalForgettingFactor > 1e-10f ? s->biasVerticalForgettingFactor : 1e-10f);
    f->biasRestW = s->biasSigmaRest * s->biasSigmaRest;
    f->qGyr = f->qInc = imuQuaternionIdentity;
    for (int i = 0; i < 3; ++i) {
        lowPassReset(&f->accLp[i], 0.0f);
        lowPassReset(&f->restGyrLp[i], 0.0f);
        lowPassReset(&f->restAccLp[i], 0.0f);
    }
    for (int i = 0; i < 6; ++i) lowPassReset(&f->rLp[i], 0.0f);
    lowPassReset(&f->rbLp[0], 0.0f);
    lowPassReset(&f->rbLp[1], 0.0f);
    f->bias.x = f->bias.y = f->bias.z = 0.0f;
    const float p0 = s->biasSigmaInit * s->biasSigmaInit;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) f->p[i][j] = i == j ? p0 : 0.0f;
    f->restTime = 0.0f;
    f->started = false;
    f->rest = false;
}

void vqfUpdate(Vqf *f, ImuVector g, ImuVector a, float dt) {
    if (!imuVectorIsFinite(g) || !imuVectorIsFinite(a) || !imuIsFinite(dt) || !(dt > 0.0f)) return;
    const VqfSettings *s = &f->settings;
    if (!f->started) {
        /* The first reading with a direction: every filter starts in its steady state there, the inclination at it. */
        const float n = imuVectorNorm(a);
        if (!(n > 0.0f)) return;
        lowPassReset(&f->accLp[0], a.x);
        lowPassReset(&f->accLp[1], a.y);
        lowPassReset(&f->accLp[2], a.z);
        lowPassReset(&f->restGyrLp[0], g.x);
        lowPassReset(&f->restGyrLp[1], g.y);
        lowPassReset(&f->restGyrLp[2], g.z);
        lowPassReset(&f->restAccLp[0], a.x);
        lowPassReset(&f->restAccLp[1], a.y);
        lowPassReset(&f->restAccLp[2], a.z);
        const ImuVector up = {a.x / n, a.y / n, a.z / n};
        f->qInc = alignToZ(up);
        float r[6];
        rotationRows(f->qInc, r);
        for (int i = 0; i < 6; ++i) lowPassReset(&f->rLp[i], r[i]);
        f->started = true;
        return;
    }

    /* Rest detection. */
    ImuVector gl, al;
    gl.x = lowPassStep(&f->restGyrLp[0], &f->restCoeffs, g.x);
    gl.y = lowPassStep(&f->restGyrLp[1], &f->restCoeffs, g.y);
    gl.z = lowPassStep(&f->restGyrLp[2], &f->restCoeffs, g.z);
    al.x = lowPassStep(&f->restAccLp[0], &f->restCoeffs, a.x);
    al.y = lowPassStep(&f->restAccLp[1], &f->restCoeffs, a.y);
    al.z = lowPassStep(&f->restAccLp[2], &f->restCoeffs, a.z);
    {
        const float dgx = g.x - gl.x, dgy = g.y - gl.y, dgz = g.z - gl.z;
        const float dax = (a.x - al.x) * VQF_G, day = (a.y - al.y) * VQF_G, daz = (a.z - al.z) * VQF_G;
        const bool still = dgx * dgx + dgy * dgy + dgz * dgz < s->restThGyr * s->restThGyr &&
                           dax * dax + day * day + daz * daz < s->restThAcc * s->restThAcc &&
                           gl.x * gl.x + gl.y * gl.y + gl.z * gl.z < s->biasClip * s->biasClip;
        f->restTime = still ? f->restTime + dt : 0.0f;
        f->rest = s->restBiasEst && f->restTime >= s->restMinT;
    }

    /* Strapdown integration of the bias-corrected rate (exact exponential step). */
    {
        const float wx = (g.x - f->bias.x) * IMU_DEG_TO_RAD, wy = (g.y - f->bias.y) * IMU_DEG_TO_RAD,
                    wz = (g.z - f->bias.z) * IMU_DEG_TO_RAD;
        const float wn = (float)sqrtf(wx * wx + wy * wy + wz * wz);
        const float angle = wn * dt;
        if (angle > 1e-12f) {
            /* cos(angle/2) and sin(angle/2)/angle: their series below 0.5 rad (exact to float), else the functions. */
            float c, k;
            if (angle < 0.5f) {
                const float a2 = angle * angle;
                c = 1.0f - a2 * (0.125f - a2 * (1.0f / 384.0f));
                k = (0.5f - a2 * (1.0f / 48.0f - a2 * (1.0f / 3840.0f))) * dt;
            } else {
                c = (float)cosf(0.5f * angle);
                k = (float)sinf(0.5f * angle) / wn;
            }
            const ImuQuaternion d = {c, wx * k, wy * k, wz * k};
            f->qGyr = imuQuaternionNormalise(imuQuaternionMultiply(f->qGyr, d));
        }
    }

    /* The specific force in the almost inertial frame, low-passed there; then in the world frame. */
    const ImuVector ai = rotate(f->qGyr, a);
    ImuVector lp;
    lp.x = lowPassStep(&f->accLp[0], &f->accCoeffs, ai.x);
    lp.y = lowPassStep(&f->accLp[1], &f->accCoeffs, ai.y);
    lp.z = lowPassStep(&f->accLp[2], &f->accCoeffs, ai.z);
    ImuVector ae = rotate(f->qInc, lp);
    const float aen = imuVectorNorm(ae);
    const bool haveUp = aen > 1e-6f;
    if (haveUp) {
        ae.x /= aen;
        ae.y /= aen;
        ae.z /= aen;
    }

    /* Gyro bias: prediction, then the rest or the motion measurement. */
    float r[6], h[3][3];
    rotationRows(imuQuaternionMultiply(f->qInc, f->qGyr), r);
    for (int i = 0; i < 6; ++i) (&h[0][0])[i] = lowPassStep(&f->rLp[i], &f->accCoeffs, r[i]);
    const float rbx = lowPassStep(&f->rbLp[0], &f->accCoeffs, r[0] * f->bias.x + r[1] * f->bias.y + r[2] * f->bias.z);
    const float rby = lowPassStep(&f->rbLp[1], &f->accCoeffs, r[3] * f->bias.x + r[4] * f->bias.y + r[5] * f->bias.z);
    if (s->restBiasEst || s->motionBiasEst) {
        for (int i = 0; i < 3; ++i) f->p[i][i] += f->biasV;
        if (f->rest) {
            static const float ex[3] = {1.0f, 0.0f, 0.0f}, ey[3] = {0.0f, 1.0f, 0.0f}, ez[3] = {0.0f, 0.0f, 1.0f};
            biasScalarUpdate(f, ex, gl.x, f->biasRestW, s->biasClip);
            biasScalarUpdate(f, ey, gl.y, f->biasRestW, s->biasClip);
            biasScalarUpdate(f, ez, gl.z, f->biasRestW, s->biasClip);
        } else if (s->motionBiasEst && haveUp) {
            /* The correction this step will apply turns by (-ae.y, ae.x) rad about world X, Y: with LP(R b_est) added back
             * it measures LP(R) b. The third row (the vertical in the body) measures 0, weakly. */
            h[2][0] = h[0][1] * h[1][2] - h[0][2] * h[1][1];
            h[2][1] = h[0][2] * h[1][0] - h[0][0] * h[1][2];
            h[2][2] = h[0][0] * h[1][1] - h[0][1] * h[1][0];
            const float k = IMU_RAD_TO_DEG / f->ts;
            biasScalarUpdate(f, h[0], -ae.y * k + rbx, f->biasMotionW, s->biasClip);
            biasScalarUpdate(f, h[1], ae.x * k + rby, f->biasMotionW, s->biasClip);
            biasScalarUpdate(f, h[2], 0.0f, f->biasVerticalW, 0.0f);
        }
        f->bias.x = clip(f->bias.x, s->biasClip);
        f->bias.y = clip(f->bias.y, s->biasClip);
        f->bias.z = clip(f->bias.z, s->biasClip);
        /* No axis becomes less certain than at the start: a row and column scaled down keep P positive definite. */
        const float p0 = s->biasSigmaInit * s->biasSigmaInit;
        for (int i = 0; i < 3; ++i) {
            if (!(f->p[i][i] > p0)) continue;
            const float k = (float)sqrtf(p0 / f->p[i][i]);
            for (int j = 0; j < 3; ++j) {
                f->p[i][j] *= k;
                f->p[j][i] *= k;
            }
        }
    }

    /* Inclination correction: the filtered vector onto world Z. */
    if (haveUp) f->qInc = imuQuaternionNormalise(imuQuaternionMultiply(alignToZ(ae), f->qInc));
}

ImuQuaternion vqfQuaternion(const Vqf *f) { return imuQuaternionNormalise(imuQuaternionMultiply(f->qInc, f->qGyr)); }

ImuVector vqfBias(const Vqf *f) { return f->bias; }

float vqfBiasSigma(const Vqf *f) {
    float m = f->p[0][0];
    if (f->p[1][1] > m) m = f->p[1][1];
    if (f->p[2][2] > m) m = f->p[2][2];
    return m > 0.0f ? (float)sqrtf(m) : 0.0f;
}

ImuOwnAngles vqfOwnAngles(const Vqf *f) { return imuOwnAnglesCourse(vqfQuaternion(f), true); }
