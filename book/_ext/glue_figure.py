"""A figure pasted from another page's glued output, with its own caption (the introduction's heat map).

MyST-NB pastes a glued image from another document only as a bare image (``{glue:any}`` with ``:doc:``); its
``{glue:figure}`` reads the page's own notebook alone.  A container of class ``glue-figure`` holding such a paste
and a caption paragraph becomes a figure here, once the image has been pasted, with the caption as the image's
alternative text::

    :::{container} glue-figure
    ```{glue:any} fig-ledger-overview
    :doc: ../notebooks/ledger.ipynb
    ```

    The caption.
    :::
"""
from docutils import nodes
from sphinx.transforms.post_transforms import SphinxPostTransform

CLASS = "glue-figure"


class GlueFigure(SphinxPostTransform):
    """Turn each ``glue-figure`` container (image pasted, then a caption paragraph) into a figure."""

    # (after MyST-NB's ReplacePendingGlueReferences, at 5, has pasted the image)
    default_priority = 10

    def run(self, **kwargs) -> None:
        for box in list(self.document.findall(nodes.container)):
            if CLASS not in box["classes"]:
                continue
            images = list(box.findall(nodes.image))
            paragraphs = [p for p in box.children
                          if isinstance(p, nodes.paragraph) and not any(True for _ in p.findall(nodes.image))]
            if len(images) != 1 or not paragraphs:
                self.document.reporter.warning(f"a {CLASS} container needs one pasted image and a caption paragraph",
                                               base_node=box)
                continue
            image = images[0]
            image.parent.remove(image)
            caption = paragraphs[-1]
            image["alt"] = image.get("alt") or caption.astext()
            figure = nodes.figure("", image, nodes.caption(caption.rawsource, "", *caption.children),
                                  ids=box["ids"], names=box["names"])
            box.replace_self(figure)


def setup(app):
    app.add_post_transform(GlueFigure)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
