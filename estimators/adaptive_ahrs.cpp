/* adaptive_ahrs.cpp - see adaptive_ahrs.h */
#include "adaptive_ahrs.h"

#include "quaternion_filters.h"

const AdaptiveAhrsSettings adaptiveAhrsDefaultSettings = {1.0f, 1.0f, 0.002f, 2.0f, 0.03f, 1.0f, 0.1f, 10.0f, 3.0f, 1.0f};

void adaptiveAhrsInit(AdaptiveAhrs *f, const AdaptiveAhrsSettings *s) {
    f->settings = *s;
    f->q = imuQuaternionIdentity;
    f->bias.x = f->bias.y = f->bias.z = 0.0f;
    f->accLp.x = f->accLp.y = 0.0f;
    f->accLp.z = 1.0f;
    f->restTimer = f->rejectTimer = 0.0f;
    f->started = false;
    f->atRest = f->rejecting = f->recovering = false;
}

void adaptiveAhrsUpdate(AdaptiveAhrs *f, ImuVector g, ImuVector a, float dt) {
    if (!imuVectorIsFinite(g) || !imuVectorIsFinite(a) || !imuIsFinite(dt) || dt < 0.0f) return;
    const AdaptiveAhrsSettings *s = &f->settings;
    const float n = imuVectorNorm(a);
    if (!f->started) {
        if (!(n > 0.0f)) return;
        f->q = quatFromAccel(a);
        f->accLp = a;
        f->started = true;
        return;
    }
    ImuVector w = {g.x * IMU_DEG_TO_RAD - f->bias.x, g.y * IMU_DEG_TO_RAD - f->bias.y, g.z * IMU_DEG_TO_RAD - f->bias.z};

    /* Rest detection: small corrected rate and a steady accelerometer, held for restTime. */
    const float kLp = dt / (0.5f + dt);
    f->accLp.x += kLp * (a.x - f->accLp.x);
    f->accLp.y += kLp * (a.y - f->accLp.y);
    f->accLp.z += kLp * (a.z - f->accLp.z);
    const ImuVector da = {a.x - f->accLp.x, a.y - f->accLp.y, a.z - f->accLp.z};
    const float restRate = s->restGyroDps * IMU_DEG_TO_RAD;
    const bool still = (w.x * w.x + w.y * w.y + w.z * w.z) < restRate * restRate && imuVectorNorm(da) < s->restAccG;
    f->restTimer = still ? f->restTimer + dt : 0.0f;
    f->atRest = f->restTimer >= s->restTime;
    if (f->atRest) {
        /* At rest the gyro reads its bias: low-pass the raw rate into it. */
        const float kb = dt / (s->biasTauRest + dt);
        f->bias.x += kb * (g.x * IMU_DEG_TO_RAD - f->bias.x);
        f->bias.y += kb * (g.y * IMU_DEG_TO_RAD - f->bias.y);
        f->bias.z += kb * (g.z * IMU_DEG_TO_RAD - f->bias.z);
    }

    /* Tilt correction from the accelerometer, unless rejected. */
    if (n > 0.0f) {
        const ImuVector m = {a.x / n, a.y / n, a.z / n};
        const ImuVector v = imuQuaternionGravity(f->q);
        const ImuVector e = {m.y * v.z - m.z * v.y, m.z * v.x - m.x * v.z, m.x * v.y - m.y * v.x};
        const float cosAngle = m.x * v.x + m.y * v.y + m.z * v.z;
        const float gateCos = cosf(s->rejectAngleDeg * IMU_DEG_TO_RAD);
        /* A norm away from 1 g is an acceleration: such a reading is never used, recovering or not (trusting it at the
         * recovery gain is what lost the attitude for good on fast translation and tapping). Only the angle gate can be
         * overruled by recovery. */
        const bool badNorm = (n - 1.0f > s->rejectNormG || 1.0f - n > s->rejectNormG) && !f->atRest;
        const bool reject = (badNorm || cosAngle < gateCos) && !f->atRest;
        /* Recovery, once started, lasts until the estimate is within 1 deg of the accelerometer. */
        if (reject && f->rejectTimer >= s->recoveryTime) f->recovering = true;
        if (f->atRest && cosAngle < 0.99939f) f->recovering = true; /* at rest and more than 2 deg off: the estimate is wrong */
        if (f->recovering && cosAngle > 0.99985f) f->recovering = false; /* cos(1 deg) */
        f->rejecting = badNorm || (reject && !f->recovering);
        f->rejectTimer = reject ? f->rejectTimer + dt : 0.0f;
        if (!f->rejecting) {
            float kp = 1.0f / s->tauAcc;
            /* The recovery boost only while the accelerometer is quiet (close to its low-pass): a board being shaken
             * gets the ordinary gain, so the shaking cannot drag the estimate at 10/tau. */
            if (f->recovering && imuVectorNorm(da) < s->restAccG) kp *= 10.0f;
            const float en = imuVectorNorm(e);
            const float kc = en > 1e-9f ? s->minCorrectionDps * IMU_DEG_TO_RAD / en : 0.0f;
            w.x += (kp + kc) * e.x;
            w.y += (kp + kc) * e.y;
            w.z += (kp + kc) * e.z;
            if (!f->atRest && !f->recovering) {
                f->bias.x -= s->biasGainMotion * e.x * dt;
                f->bias.y -= s->biasGainMotion * e.y * dt;
                f->bias.z -= s->biasGainMotion * e.z * dt;
            }
        }
    }
    f->q = quatIntegrate(f->q, w, dt);
}

ImuQuaternion adaptiveAhrsQuaternion(const AdaptiveAhrs *f) { return f->q; }

ImuOwnAngles adaptiveAhrsOwnAngles(const AdaptiveAhrs *f) { return imuOwnAnglesCourse(adaptiveAhrsQuaternion(f), true); }
