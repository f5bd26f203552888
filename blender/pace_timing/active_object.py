"""What every pace operator shares: it works on the active object, polled on that alone (not on an
area), so that scripts can call it in blender -b too; and each is one undo step in the UI."""


class ActiveObjectOperator:
    """A mixin for bpy.types.Operator subclasses."""

    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return context.active_object is not None
