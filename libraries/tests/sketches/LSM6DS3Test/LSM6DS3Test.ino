// LSM6DS3Test - exercises the whole LSM6DS3 API the way the course's sketches do (Seeed Grove IMU 6DOF at 0x6A).
#include "LSM6DS3.h"
#include "Wire.h"

LSM6DS3 myIMU(I2C_MODE, 0x6A);  // I2C, address 0x6A
LSM6DS3 imuDefault;             // the constructor's defaults: I2C_MODE, 0x6A
LSM6DS3 imuSpi(SPI_MODE, 10);   // compiles; begin() returns IMU_HW_ERROR (no SPI on the bench)

void setup() {
  Serial.begin(9600);
  while (!Serial) {
  }
  // Settings may be edited before begin()
  myIMU.settings.accelRange = 16;
  myIMU.settings.accelSampleRate = 416;
  myIMU.settings.accelBandWidth = 100;
  myIMU.settings.gyroRange = 2000;
  myIMU.settings.gyroSampleRate = 416;
  if (myIMU.begin() != 0) {
    Serial.println("Device error");
  } else {
    Serial.println("Device OK!");
  }
  if (imuSpi.begin() != IMU_SUCCESS) Serial.println("SPI not available");

  // Low-level access, as the rig's sketch does
  uint8_t errorAccumulator = 0;
  errorAccumulator += myIMU.writeRegister(LSM6DS3_ACC_GYRO_CTRL1_XL, 0x64);
  errorAccumulator += myIMU.writeRegister(LSM6DS3_ACC_GYRO_CTRL2_G, 0x6C);
  errorAccumulator += myIMU.writeRegister(LSM6DS3_ACC_GYRO_CTRL3_C,
                                          LSM6DS3_ACC_GYRO_IF_INC_ENABLED | LSM6DS3_ACC_GYRO_BLE_LSB |
                                              LSM6DS3_ACC_GYRO_BDU_CONTINUOS);
  errorAccumulator += myIMU.writeRegister(LSM6DS3_ACC_GYRO_CTRL4_C, LSM6DS3_ACC_GYRO_BW_SCAL_ODR_ENABLED);
  errorAccumulator += myIMU.writeRegister(LSM6DS3_ACC_GYRO_CTRL9_XL, LSM6DS3_ACC_GYRO_XEN_XL_ENABLED |
                                                                        LSM6DS3_ACC_GYRO_YEN_XL_ENABLED |
                                                                        LSM6DS3_ACC_GYRO_ZEN_XL_ENABLED);
  errorAccumulator += myIMU.writeRegister(LSM6DS3_ACC_GYRO_CTRL10_C, 0x38);
  if (errorAccumulator) Serial.println("Problem configuring the device.");

  uint8_t who = 0;
  myIMU.readRegister(&who, LSM6DS3_ACC_GYRO_WHO_AM_I_REG);
  Serial.print("WHO_AM_I = 0x");
  Serial.println(who, HEX);
  if (who == LSM6DS3_ACC_GYRO_WHO_AM_I || who == LSM6DS3_C_ACC_GYRO_WHO_AM_I) Serial.println("LSM6DS3 family");

  uint8_t dataToWrite = 0;
  dataToWrite |= LSM6DS3_ACC_GYRO_BW_XL_100Hz;
  dataToWrite |= LSM6DS3_ACC_GYRO_FS_XL_8g;
  dataToWrite |= LSM6DS3_ACC_GYRO_ODR_XL_104Hz;
  myIMU.writeRegister(LSM6DS3_ACC_GYRO_CTRL1_XL, dataToWrite);
  myIMU.readRegister(&dataToWrite, LSM6DS3_ACC_GYRO_CTRL4_C);
  dataToWrite &= ~((uint8_t)LSM6DS3_ACC_GYRO_BW_SCAL_ODR_ENABLED);
  myIMU.writeRegister(LSM6DS3_ACC_GYRO_CTRL4_C, dataToWrite);

  myIMU.settings.fifoModeWord = 6;
  myIMU.fifoBegin();
  myIMU.fifoClear();
  if (myIMU.fifoGetStatus() & 0x8000) Serial.println(myIMU.fifoRead());
  myIMU.fifoEnd();
  myIMU.embeddedPage();
  myIMU.basePage();
}

void loop() {
  // Raw values, as the rig's sketch reads them (6 bytes in one burst)
  uint8_t raw[6];
  myIMU.readRegisterRegion(raw, LSM6DS3_ACC_GYRO_OUTX_L_XL, 6);
  int16_t ax = (int16_t)(raw[1] << 8 | raw[0]);
  int16_t gz = 0;
  myIMU.readRegisterInt16(&gz, LSM6DS3_ACC_GYRO_OUTZ_L_G);

  Serial.print("\nAccelerometer:\n");
  Serial.print(" X1 = ");
  Serial.println(myIMU.readFloatAccelX(), 4);
  Serial.print(" Y1 = ");
  Serial.println(myIMU.readFloatAccelY(), 4);
  Serial.print(" Z1 = ");
  Serial.println(myIMU.readFloatAccelZ(), 4);

  Serial.print("\nGyroscope:\n");
  Serial.print(" X1 = ");
  Serial.println(myIMU.readFloatGyroX(), 4);
  Serial.print(" Y1 = ");
  Serial.println(myIMU.readFloatGyroY(), 4);
  Serial.print(" Z1 = ");
  Serial.println(myIMU.readFloatGyroZ(), 4);

  Serial.print("\nThermometer:\n");
  Serial.print(" Degrees C1 = ");
  Serial.println(myIMU.readTempC(), 4);
  Serial.print(" Degrees F1 = ");
  Serial.println(myIMU.readTempF(), 4);

  Serial.print(myIMU.readRawAccelX());
  Serial.print(',');
  Serial.print(myIMU.readRawAccelY());
  Serial.print(',');
  Serial.print(myIMU.readRawAccelZ());
  Serial.print(',');
  Serial.print(myIMU.readRawGyroX());
  Serial.print(',');
  Serial.print(myIMU.readRawGyroY());
  Serial.print(',');
  Serial.print(myIMU.readRawGyroZ());
  Serial.print(',');
  Serial.print(myIMU.readRawTemp());
  Serial.print(',');
  Serial.print(myIMU.calcAccel(ax), 4);
  Serial.print(',');
  Serial.print(myIMU.calcGyro(gz), 4);
  Serial.print(',');
  Serial.print(myIMU.allOnesCounter);
  Serial.print(',');
  Serial.println(myIMU.nonSuccessCounter);
  delay(1000);
}
