package org.pddls.resolver;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.function.Supplier;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;

/** Inputs the resolver refuses: the error's code, and the line it points at. */
class ResolverErrorsTest {

  private static final Resolver RESOLVER = Inputs.resolver(Workshop.kb());


  static Stream<Arguments> cases() {
    Problem ok =Workshop.problem("hammer1 - hammer bench - place", "");
    return Stream.of(
        Arguments.of("resolve-contradicted-init", "problem.pddls", 4, (Supplier<List<Domain>>) () -> List.of(Workshop.workshop()), Workshop.problem("hammer1 - hammer bench - place", "(broken hammer1)")),
        Arguments.of("resolve-contradicted-type", "problem.pddls", 3, (Supplier<List<Domain>>) () -> List.of(Workshop.workshop()), Workshop.problem("hammer1 bench - place", "")),
        Arguments.of("resolve-conflict", "vendor-b.pddls", 5, (Supplier<List<Domain>>) () -> List.of(Workshop.workshop(), Workshop.vendorB("near - ex:far", "(near ?i - implement ?s - spot)")), ok),
        Arguments.of("resolve-conflict", "vendor-b.pddls", 5, (Supplier<List<Domain>>) () -> List.of(Workshop.workshop(), Workshop.vendorB("", "(near ?i - implement)")), ok),
        Arguments.of("resolve-unknown-domain", "problem.pddls", 1, (Supplier<List<Domain>>) () -> List.of(Workshop.workshop(), Workshop.vendorB("", "")), Workshop.problem("nowhere", "bench", "", "(used bench)")));
  }

  @ParameterizedTest(name = "{0} at {1}:{2}")
  @MethodSource("cases")
  void refuses(String code, String file, int line, Supplier<List<Domain>> domains, Problem problem) {
    ResolverException e = assertThrows(ResolverException.class, () -> RESOLVER.resolve(domains.get(), problem, null));
    Diagnostic d = e.errors().get(0);
    assertEquals(code, d.code(), e.getMessage());
    assertEquals(file, d.span().file(), e.getMessage());
    assertEquals(line, d.span().line(), e.getMessage());
    assertTrue(e.getMessage().contains(file), e.getMessage());
    assertTrue(!code.equals("resolve-conflict") || d.message().contains("workshop.pddls:6"), "names the first declaration");
  }
}
