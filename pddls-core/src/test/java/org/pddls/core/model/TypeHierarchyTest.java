package org.pddls.core.model;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;

class TypeHierarchyTest {

  private static TypedName either(String name, String... parents) {
    return new TypedName(name, new Type.Either(List.of(parents)), SourceSpan.NONE);
  }

  // truck - vehicle; amphibian - (either car boat); car boat - vehicle; Seaplane declared twice.
  private final TypeHierarchy types = TypeHierarchy.of(List.of(
      TypedName.of("truck", "vehicle"),
      either("amphibian", "car", "boat"),
      TypedName.of("car", "Vehicle"),
      TypedName.of("boat", "vehicle"),
      TypedName.of("seaplane", "boat"),
      TypedName.of("Seaplane", "aircraft"),
      TypedName.of("aircraft", null)));

  @Test
  void eitherParentsAreAllAncestors() {
    assertEquals(Set.of("car", "boat", "vehicle"), types.ancestors("amphibian"));
    assertTrue(types.isSubtype("amphibian", "boat"));
    assertTrue(types.isSubtype("AMPHIBIAN", "car"));
  }

  @Test
  void everyDeclarationOfATypeAddsItsParents() {
    assertEquals(Set.of("boat", "vehicle", "aircraft"), types.ancestors("seaplane"));
    assertEquals(Set.of("seaplane"), types.descendants("aircraft"));
    assertEquals(Set.of("truck", "amphibian", "car", "boat", "seaplane"), types.descendants("vehicle"));
  }

  @Test
  void objectIsAboveEverythingAndUndeclaredTypesAreOnlyThemselves() {
    assertTrue(types.isSubtype("truck", "object"));
    assertTrue(types.isDeclared("vehicle"));
    assertFalse(types.isDeclared("rocket"));
    assertFalse(types.isSubtype("rocket", "vehicle"));
    assertEquals(Set.of("truck", "vehicle", "object"), types.selfAndAncestors("truck"));
  }

  @Test
  void fitsTakesEitherOnBothSides() {
    assertTrue(types.fits(Type.of("truck"), new Type.Either(List.of("boat", "vehicle"))));
    assertTrue(types.fits(new Type.Either(List.of("aircraft", "truck")), Type.of("vehicle")));
    assertFalse(types.fits(Type.of("aircraft"), Type.of("vehicle")));
    assertTrue(types.fits(null, null));
    assertFalse(types.fits(null, Type.of("vehicle")));
  }

  @Test
  void mostSpecificFollowsEveryParent() {
    // boat is amphibian's second parent: a walk along the first parent alone would miss it.
    assertEquals("amphibian", types.mostSpecific(List.of("boat", "amphibian")));
    assertEquals("seaplane", types.mostSpecific(List.of("aircraft", "seaplane", "vehicle")));
    assertEquals("truck", types.mostSpecific(List.of("truck", "aircraft")));
    assertEquals("aircraft", types.mostSpecific(List.of("vehicle", "aircraft"), (a, b) -> a.equals("aircraft")));
  }

  @Test
  void cyclesAreFoundAndDoNotLoop() {
    TypeHierarchy cyclic = TypeHierarchy.of(List.of(
        TypedName.of("a", "b"), TypedName.of("b", "c"), TypedName.of("c", "a"), TypedName.of("d", "a")));
    assertEquals(Set.of("a", "b", "c"), cyclic.typesOnCycles());
    assertTrue(cyclic.isSubtype("d", "c"));
  }
}
