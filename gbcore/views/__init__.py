"""What a reader sees: figures, explorer models and widgets (the only layer that imports matplotlib or ipywidgets).

* :mod:`.plotting` — one figure function per book figure;
* :mod:`.explore` — the explorer models (pure functions of their controls);
* :mod:`.widgets` — the ipywidgets explorers built on them.

Examples
--------
>>> import matplotlib.pyplot as plt
>>> from gbcore.views.explore import stability_view
>>> from gbcore.views.plotting.stability import plot_stability_explorer
>>> fig = plot_stability_explorer(stability_view(supply_pressure=5.0, support_damping=1.0))   # the explorer's figure
>>> type(fig).__name__
'Figure'
>>> plt.close(fig)
"""
