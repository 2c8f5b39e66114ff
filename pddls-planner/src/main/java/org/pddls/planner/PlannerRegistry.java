package org.pddls.planner;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.ServiceLoader;
import org.pddls.planner.internal.provider.CommandProvider;
import org.pddls.planner.internal.provider.EmbeddedProvider;
import org.pddls.planner.internal.provider.EnhspProvider;
import org.pddls.planner.internal.provider.FastDownwardProvider;

/**
 * The planners a front end can choose by name: the built-in providers, then those that
 * {@link ServiceLoader} finds for {@link PlannerProvider} (looked at only when a name is not built in,
 * so that choosing a built-in planner loads no services). Names are case-insensitive.
 */
public final class PlannerRegistry {

  private static final List<PlannerProvider> BUILT_IN = List.of(
      new EmbeddedProvider(), new FastDownwardProvider(), new EnhspProvider(), new CommandProvider());

  private PlannerRegistry() {}

  /** The provider named {@code name}, built-in first. */
  public static Optional<PlannerProvider> find(String name) {
    String key = name.toLowerCase(Locale.ROOT);
    for (PlannerProvider provider : BUILT_IN) {
      if (provider.name().equals(key)) {
        return Optional.of(provider);
      }
    }
    for (PlannerProvider provider : ServiceLoader.load(PlannerProvider.class)) {
      if (provider.name().toLowerCase(Locale.ROOT).equals(key)) {
        return Optional.of(provider);
      }
    }
    return Optional.empty();
  }

  /** The built-in providers' names, in the order they are documented. */
  public static List<String> builtInNames() {
    List<String> names = new ArrayList<>();
    BUILT_IN.forEach(provider -> names.add(provider.name()));
    return List.copyOf(names);
  }
}
