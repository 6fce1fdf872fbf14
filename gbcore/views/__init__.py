"""What a reader sees: figures, explorer models and widgets (the only layer that imports matplotlib or ipywidgets).

* :mod:`.plotting` — one figure function per book figure;
* :mod:`.explore` — the explorer models (pure functions of their controls);
* :mod:`.widgets` — the ipywidgets explorers built on them.
"""
