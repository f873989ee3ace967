/* kalman.cpp - see kalman.h */
#include "kalman.h"

#include "accel_tilt.h"

const KalmanSettings kalmanDefaultSettings = {0.001f, 0.003f, 0.03f};

static void axisStart(KalmanAxis *a, float angle) {
    a->angle = angle;
    a->bias = 0.0f;
    a->p[0][0] = a->p[0][1] = a->p[1][0] = a->p[1][1] = 0.0f;
}

void kalmanInit(Kalman *f, const KalmanSettings *s) {
    f->settings = *s;
    axisStart(&f->roll, 0.0f);
    axisStart(&f->pitch, 0.0f);
    f->yaw = 0.0f;
    f->started = false;
}

void kalmanAxisStep(KalmanAxis *a, const KalmanSettings *s, float rate, float measured, float dt) {
    /* A measurement across the +-180 deg seam restarts the axis there (the estimate would otherwise sweep round). */
    if (measured - a->angle > 180.0f || measured - a->angle < -180.0f) {
        a->angle = measured;
        return;
    }
    a->angle += dt * (rate - a->bias);
    a->p[0][0] += dt * (dt * a->p[1][1] - a->p[0][1] - a->p[1][0] + s->qAngle);
    a->p[0][1] -= dt * a->p[1][1];
    a->p[1][0] -= dt * a->p[1][1];
    a->p[1][1] += s->qBias * dt;
    const float S = a->p[0][0] + s->rMeasure;
    if (!(S > 0.0f)) return;
    const float k0 = a->p[0][0] / S, k1 = a->p[1][0] / S;
    const float y = measured - a->angle;
    a->angle += k0 * y;
    a->bias += k1 * y;
    const float p00 = a->p[0][0], p01 = a->p[0][1];
    a->p[0][0] -= k0 * p00;
    a->p[0][1] -= k0 * p01;
    a->p[1][0] -= k1 * p00;
    a->p[1][1] -= k1 * p01;
}

void kalmanUpdate(Kalman *f, ImuVector g, ImuVector a, float dt) {
    if (!imuVectorIsFinite(g) || !imuVectorIsFinite(a) || !imuIsFinite(dt)) return;
    const bool haveAccel = !imuVectorIsZero(a);
    float roll = f->roll.angle, pitch = f->pitch.angle;
    if (haveAccel) accelTiltAngles(1, a, &roll, &pitch);
    if (!f->started) {
        axisStart(&f->roll, roll);
        axisStart(&f->pitch, pitch);
        f->started = haveAccel;
        return;
    }
    kalmanAxisStep(&f->roll, &f->settings, g.x, roll, dt);
    kalmanAxisStep(&f->pitch, &f->settings, g.y, pitch, dt);
    f->yaw = imuWrap180(f->yaw + g.z * dt);
}

ImuOwnAngles kalmanOwnAngles(const Kalman *f) {
    return imuOwnAnglesEuler(f->roll.angle, f->pitch.angle, f->yaw, true);
}

ImuQuaternion kalmanQuaternion(const Kalman *f) {
    ImuEuler e = {imuClamp(f->roll.angle, -90.0f, 90.0f), f->pitch.angle, f->yaw};
    return imuEulerToQuaternion(e);
}
