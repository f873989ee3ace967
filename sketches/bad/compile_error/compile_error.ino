/*
 * compile_error - intentional failure: an undeclared identifier (a student's typo: the variable is "lacet" but the
 * print uses "lacet_gyr"). The sketch must NOT compile; the IDE (and any bench building it) must report exactly:
 *
 *   compile_error.ino:20:18: error: 'lacet_gyr' was not declared in this scope
 *
 * (line 20, column 18: the "l" of lacet_gyr in "  Serial.println(lacet_gyr);", counted in this .ino file as the
 * IDE's #line directives map it, with avr-g++ 5.4; in a UTF-8 locale gcc prints the name between ‘ and ’ instead of
 * plain quotes). Nothing else in the file is wrong.
 */
float lacet = 0;

void setup() {
  Serial.begin(115200);
}

void loop() {
  lacet += 0.36;
  Serial.print("lacet = ");
  Serial.println(lacet_gyr);
  delay(10);
}
