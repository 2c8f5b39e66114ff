package org.pddls.bench;

import java.io.IOException;
import java.util.SplittableRandom;

/**
 * How a generated logistics problem spends its init atoms. The shapes differ in objects per atom, which
 * matters because a parser's semantic checks may look objects up: SPARSE grows the objects with the atoms
 * (about 0.8 objects per atom, as large IPC problems do), DENSE keeps them at about 2 sqrt(atoms) (a road
 * between nearly every pair of places).
 */
public enum ProblemShape {

  /** Cities of ten places (one an airport) on a ring of two-way roads, a truck per city; packages fill up. */
  SPARSE {
    private static final int PLACES_PER_CITY = 10;
    private static final int CITIES_PER_AIRPLANE = 10;

    @Override
    void write(ProblemText t, int atoms, SplittableRandom random) throws IOException {
      int perCity = PLACES_PER_CITY * 3 + 1; // 10 in-city, 20 road, 1 truck at
      int cities = Math.max(1, atoms / (3 * perCity));
      int airplanes = (cities + CITIES_PER_AIRPLANE - 1) / CITIES_PER_AIRPLANE;
      int packages = atoms - cities * perCity - airplanes;
      int places = cities * PLACES_PER_CITY;
      t.raw("  (:objects\n");
      t.names("c", cities, "city");
      t.names("ap", cities, "airport");
      t.names("l", places - cities, "place");
      t.names("t", cities, "truck");
      t.names("a", airplanes, "airplane");
      t.names("p", packages, "package");
      t.raw("  )\n  (:init\n");
      for (int c = 0; c < cities; c++) {
        for (int k = 0; k < PLACES_PER_CITY; k++) {
          t.atom("in-city", place(c, k), "c" + c);
        }
        for (int k = 0; k < PLACES_PER_CITY; k++) {
          String here = place(c, k);
          String next = place(c, (k + 1) % PLACES_PER_CITY);
          t.atom("road", here, next);
          t.atom("road", next, here);
        }
        t.atom("at", "t" + c, place(c, 1));
      }
      for (int a = 0; a < airplanes; a++) {
        t.atom("at", "a" + a, "ap" + (a * CITIES_PER_AIRPLANE));
      }
      for (int p = 0; p < packages; p++) {
        int where = random.nextInt(places);
        t.atom("at", "p" + p, place(where / PLACES_PER_CITY, where % PLACES_PER_CITY));
      }
      t.raw("  )\n  (:goal (and\n");
      for (int p = 0; p < packages; p += 100) {
        int where = random.nextInt(places);
        t.atom("at", "p" + p, place(where / PLACES_PER_CITY, where % PLACES_PER_CITY));
      }
      t.raw("  ))\n");
    }

    /** Place {@code k} of city {@code c}: place 0 is the city's airport. */
    private String place(int c, int k) {
      return k == 0 ? "ap" + c : "l" + (c * (PLACES_PER_CITY - 1) + k - 1);
    }
  },

  /** sqrt(atoms) + 10 places in a few cities, a package per place; roads between ordered pairs fill up. */
  DENSE {
    private static final int PLACES_PER_CITY = 250;

    @Override
    void write(ProblemText t, int atoms, SplittableRandom random) throws IOException {
      int places = (int) Math.ceil(Math.sqrt(atoms)) + 10;
      int cities = 1 + places / PLACES_PER_CITY;
      int roads = atoms - places - cities - 1 - places; // in-city, trucks, the airplane, packages
      t.raw("  (:objects\n");
      t.names("c", cities, "city");
      t.names("ap", cities, "airport");
      t.names("l", places - cities, "place");
      t.names("t", cities, "truck");
      t.names("a", 1, "airplane");
      t.names("p", places, "package");
      t.raw("  )\n  (:init\n");
      for (int k = 0; k < places; k++) {
        t.atom("in-city", place(k, cities), "c" + k % cities);
      }
      for (int c = 0; c < cities; c++) {
        t.atom("at", "t" + c, "ap" + c);
      }
      t.atom("at", "a0", "ap0");
      for (int p = 0; p < places; p++) {
        t.atom("at", "p" + p, place(random.nextInt(places), cities));
      }
      int written = 0;
      for (int i = 0; i < places && written < roads; i++) {
        for (int j = 0; j < places && written < roads; j++) {
          if (i != j) {
            t.atom("road", place(i, cities), place(j, cities));
            written++;
          }
        }
      }
      t.raw("  )\n  (:goal (and\n");
      for (int p = 0; p < places; p += 10) {
        t.atom("at", "p" + p, place(random.nextInt(places), cities));
      }
      t.raw("  ))\n");
    }

    /** Places below {@code cities} are the airports; city of place k is k mod cities. */
    private String place(int k, int cities) {
      return k < cities ? "ap" + k : "l" + (k - cities);
    }
  };

  /** Writes the {@code :objects}, {@code :init} and {@code :goal} sections with exactly {@code atoms} atoms. */
  abstract void write(ProblemText t, int atoms, SplittableRandom random) throws IOException;

  String label() {
    return name().toLowerCase(java.util.Locale.ROOT);
  }
}
