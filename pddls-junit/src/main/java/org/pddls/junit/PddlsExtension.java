package org.pddls.junit;

import org.junit.jupiter.api.extension.AfterAllCallback;
import org.junit.jupiter.api.extension.AfterEachCallback;
import org.junit.jupiter.api.extension.BeforeAllCallback;
import org.junit.jupiter.api.extension.BeforeEachCallback;
import org.junit.jupiter.api.extension.ExtensionContext;
import org.junit.jupiter.api.extension.ParameterContext;
import org.junit.jupiter.api.extension.ParameterResolver;

/**
 * Keeps {@link ScenarioResolvers} for a test class ({@code @ExtendWith(PddlsExtension.class)}): every test of
 * the class, and its {@code @BeforeAll}/{@code @BeforeEach} methods, resolve scenarios of the same knowledge
 * with one resolver. A {@link ScenarioResolvers} parameter is injected. Without the extension each
 * assertion builds its own resolver.
 */
public final class PddlsExtension
    implements BeforeAllCallback, AfterAllCallback, BeforeEachCallback, AfterEachCallback, ParameterResolver {

  private static final ExtensionContext.Namespace NS = ExtensionContext.Namespace.create(PddlsExtension.class);

  private static ScenarioResolvers resolvers(ExtensionContext context) {
    // The class's context: a method's, a parameterized invocation's parent chain leads to it.
    ExtensionContext classContext = context;
    while (classContext.getTestMethod().isPresent() && classContext.getParent().isPresent()) {
      classContext = classContext.getParent().get();
    }
    return classContext.getStore(NS).getOrComputeIfAbsent(ScenarioResolvers.class, k -> new ScenarioResolvers(),
        ScenarioResolvers.class);
  }

  @Override
  public void beforeAll(ExtensionContext context) {
    ScenarioResolvers.setCurrent(resolvers(context));
  }

  @Override
  public void afterAll(ExtensionContext context) {
    ScenarioResolvers.setCurrent(null);
  }

  @Override
  public void beforeEach(ExtensionContext context) {
    ScenarioResolvers.setCurrent(resolvers(context));
  }

  @Override
  public void afterEach(ExtensionContext context) {
    ScenarioResolvers.setCurrent(null);
  }

  @Override
  public boolean supportsParameter(ParameterContext parameter, ExtensionContext context) {
    return parameter.getParameter().getType() == ScenarioResolvers.class;
  }

  @Override
  public Object resolveParameter(ParameterContext parameter, ExtensionContext context) {
    return resolvers(context);
  }
}
