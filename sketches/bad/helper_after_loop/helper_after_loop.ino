/*
 * helper_after_loop - must compile: every helper is defined AFTER loop() (and one after its first use in another
 * helper), as students write them. A plain C++ compiler rejects this; the Arduino IDE accepts it because its builder
 * inserts a prototype for each function before the first definition. Helpers with a reference parameter, a pointer
 * parameter, a struct return type declared before them, an unsigned long return and a const char* parameter.
 * Expected serial output (10 lines/s, whatever the motion): "etat=OK moyenne=2.50 max=4 t=<millis> nom=imubench",
 * then "compteur=N" on the next line with N = 1, 2, 3 ...
 */
struct Stats {
  float moyenne;
  int maximum;
};

int valeurs[4] = {1, 2, 3, 4};
unsigned int compteur = 0;

void setup() {
  Serial.begin(115200);
}

void loop() {
  Stats s = statistiques(valeurs, 4);
  afficher(s, "imubench");
  incrementer(compteur);
  Serial.print("compteur=");
  Serial.println(compteur);
  delay(100);
}

Stats statistiques(const int *v, int n) {
  Stats s;
  s.moyenne = moyenne(v, n);
  s.maximum = v[0];
  for (int i = 1; i < n; i++) if (v[i] > s.maximum) s.maximum = v[i];
  return s;
}

float moyenne(const int *v, int n) {
  long somme = 0;
  for (int i = 0; i < n; i++) somme += v[i];
  return (float)somme / n;
}

void afficher(const Stats &s, const char *nom) {
  Serial.print("etat=");
  Serial.print(etat());
  Serial.print(" moyenne=");
  Serial.print(s.moyenne);
  Serial.print(" max=");
  Serial.print(s.maximum);
  Serial.print(" t=");
  Serial.print(temps());
  Serial.print(" nom=");
  Serial.println(nom);
}

void incrementer(unsigned int &c) { c++; }

const char *etat() { return "OK"; }

unsigned long temps() { return millis(); }
