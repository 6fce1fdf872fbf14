"""What a reader sees: figures, explorer models and widgets (the only layer that imports matplotlib or ipywidgets).

* :mod:`.plotting` — one figure function per book figure;
* :mod:`.explore` — the explorer models (pure functions of their controls);
* :mod:`.widgets` — the ipywidgets explorers built on them.

Examples
--------
>>> import matplotlib.pyplot as plt
>>> from gbcore.views.explore import film_view
>>> from gbcore.views.plotting.film import plot_film_explorer
>>> # the film explorer's figure at P̄s = 2
>>> fig = plot_film_explorer(film_view(supply_pressure=2.0))
>>> type(fig).__name__
'Figure'
>>> plt.close(fig)
"""
