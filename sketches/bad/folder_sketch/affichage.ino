// Second tab of folder_sketch: appended to folder_sketch.ino by the IDE, so it sees `derniers` and `Angles`.

void afficherAngles() {
  Serial.print(prefixe());
  Serial.print("roll=");
  Serial.print(derniers.roll, 1);
  Serial.print(" pitch=");
  Serial.println(derniers.pitch, 1);
}

const char *prefixe() { return "[folder_sketch] "; }
