package org.pddls.planner.internal.search;

import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.lang.management.MemoryUsage;
import java.util.List;

/**
 * The heap a search may fill: exceeded when the heap still in use after the last garbage collection
 * (what the collector found live, so garbage never counts) passes the budget. Read every few hundred
 * expansions, with the clock.
 */
final class MemoryBudget {

  private static final List<MemoryPoolMXBean> HEAP_POOLS = ManagementFactory.getMemoryPoolMXBeans().stream()
      .filter(pool -> pool.getType() == MemoryType.HEAP && pool.isCollectionUsageThresholdSupported())
      .toList();

  private final long bytes;

  MemoryBudget(long bytes) {
    this.bytes = bytes;
  }

  long bytes() {
    return bytes;
  }

  boolean exceeded() {
    long live = 0;
    for (MemoryPoolMXBean pool : HEAP_POOLS) {
      MemoryUsage usage = pool.getCollectionUsage();
      if (usage != null) {
        live += usage.getUsed();
      }
    }
    return live > bytes;
  }
}
